// Tests of common/bounded_queue.hpp: first in, first out; push() waits while the queue is full and
// pop() while it is empty; close() wakes both, refuses later pushes and lets pops drain what is
// left; many producers and consumers lose and duplicate nothing.
#include "dqanim/common/bounded_queue.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

namespace dqanim {
namespace {

using namespace std::chrono_literals;

/// Long enough for a thread that should not wait to have finished; a thread that is still
/// running after it is waiting.
constexpr auto kSettle = 100ms;

/// Spins until `done` or about 10 s have passed; whether `done` became true.
bool eventually(const std::atomic<bool>& done) {
  for (int i = 0; i < 1000 && !done; ++i) std::this_thread::sleep_for(10ms);
  return done;
}

TEST(BoundedQueue, FirstInFirstOut) {
  BoundedQueue<int> queue(3);
  EXPECT_EQ(queue.capacity(), 3u);
  EXPECT_TRUE(queue.push(1));
  EXPECT_TRUE(queue.push(2));
  EXPECT_TRUE(queue.push(3));
  EXPECT_EQ(queue.pop(), 1);
  EXPECT_TRUE(queue.push(4));
  EXPECT_EQ(queue.pop(), 2);
  EXPECT_EQ(queue.pop(), 3);
  EXPECT_EQ(queue.pop(), 4);
}

TEST(BoundedQueue, HoldsMoveOnlyValues) {
  BoundedQueue<std::unique_ptr<int>> queue(1);
  EXPECT_TRUE(queue.push(std::make_unique<int>(7)));
  std::optional<std::unique_ptr<int>> got = queue.pop();
  ASSERT_TRUE(got.has_value());
  ASSERT_NE(*got, nullptr);
  EXPECT_EQ(**got, 7);
}

TEST(BoundedQueue, PushWaitsWhileTheQueueIsFull) {
  BoundedQueue<int> queue(2);
  ASSERT_TRUE(queue.push(1));
  ASSERT_TRUE(queue.push(2));
  std::atomic<bool> pushed{false};
  std::thread producer([&] {
    EXPECT_TRUE(queue.push(3));
    pushed = true;
  });
  std::this_thread::sleep_for(kSettle);
  EXPECT_FALSE(pushed) << "push() did not wait for room in a full queue";
  EXPECT_EQ(queue.pop(), 1);  // makes room
  EXPECT_TRUE(eventually(pushed));
  producer.join();
  EXPECT_EQ(queue.pop(), 2);
  EXPECT_EQ(queue.pop(), 3);
}

TEST(BoundedQueue, PopWaitsWhileTheQueueIsEmpty) {
  BoundedQueue<int> queue(1);
  std::atomic<bool> popped{false};
  std::optional<int> got;
  std::thread consumer([&] {
    got = queue.pop();
    popped = true;
  });
  std::this_thread::sleep_for(kSettle);
  EXPECT_FALSE(popped) << "pop() did not wait for a value";
  ASSERT_TRUE(queue.push(9));
  EXPECT_TRUE(eventually(popped));
  consumer.join();
  EXPECT_EQ(got, 9);
}

TEST(BoundedQueue, CloseWakesAWaitingPopWithNothing) {
  BoundedQueue<int> queue(1);
  std::atomic<bool> popped{false};
  std::optional<int> got = 0;
  std::thread consumer([&] {
    got = queue.pop();
    popped = true;
  });
  std::this_thread::sleep_for(kSettle);
  EXPECT_FALSE(popped);
  queue.close();
  EXPECT_TRUE(eventually(popped));
  consumer.join();
  EXPECT_EQ(got, std::nullopt);
}

TEST(BoundedQueue, CloseWakesAWaitingPushWhichDropsItsValue) {
  BoundedQueue<int> queue(1);
  ASSERT_TRUE(queue.push(1));
  std::atomic<bool> returned{false};
  bool accepted = true;
  std::thread producer([&] {
    accepted = queue.push(2);
    returned = true;
  });
  std::this_thread::sleep_for(kSettle);
  EXPECT_FALSE(returned);
  queue.close();
  EXPECT_TRUE(eventually(returned));
  producer.join();
  EXPECT_FALSE(accepted);
  EXPECT_EQ(queue.pop(), 1);  // what was in the queue before close() is still there
  EXPECT_EQ(queue.pop(), std::nullopt) << "the dropped value reached the queue";
}

TEST(BoundedQueue, AfterCloseNoPushAndPopsDrainThenReturnNothing) {
  BoundedQueue<int> queue(4);
  ASSERT_TRUE(queue.push(1));
  ASSERT_TRUE(queue.push(2));
  queue.close();
  EXPECT_FALSE(queue.push(3));
  EXPECT_EQ(queue.pop(), 1);
  EXPECT_EQ(queue.pop(), 2);
  EXPECT_EQ(queue.pop(), std::nullopt);
  EXPECT_EQ(queue.pop(), std::nullopt);  // and stays so, without waiting
}

TEST(BoundedQueue, ManyProducersAndConsumersLoseNothingAndKeepEachProducersOrder) {
  constexpr int kProducers = 4, kConsumers = 3, kPerProducer = 2000;
  BoundedQueue<int> queue(3);
  // Value p · kPerProducer + i is producer p's i-th push.
  std::vector<std::thread> producers, consumers;
  std::vector<std::vector<int>> received(kConsumers);
  for (int c = 0; c < kConsumers; ++c) {
    consumers.emplace_back([&, c] {
      while (std::optional<int> v = queue.pop()) received[c].push_back(*v);
    });
  }
  for (int p = 0; p < kProducers; ++p) {
    producers.emplace_back([&, p] {
      for (int i = 0; i < kPerProducer; ++i) EXPECT_TRUE(queue.push(p * kPerProducer + i));
    });
  }
  for (std::thread& t : producers) t.join();
  queue.close();
  for (std::thread& t : consumers) t.join();

  std::vector<int> times_received(kProducers * kPerProducer, 0);
  for (const std::vector<int>& values : received) {
    // One queue, so every consumer sees each producer's values in the order they were pushed.
    std::vector<int> last(kProducers, -1);
    for (int v : values) {
      ++times_received[static_cast<std::size_t>(v)];
      const int p = v / kPerProducer;
      EXPECT_GT(v, last[static_cast<std::size_t>(p)]) << "producer " << p << " out of order";
      last[static_cast<std::size_t>(p)] = v;
    }
  }
  for (std::size_t v = 0; v < times_received.size(); ++v) {
    ASSERT_EQ(times_received[v], 1) << "value " << v;
  }
}

#ifndef DQANIM_NO_ASSERT
TEST(BoundedQueueDeathTest, ACapacityOfZeroStopsWithTheConstructorsName) {
  EXPECT_DEATH(BoundedQueue<int>{0},
               "^dqanim::BoundedQueue::BoundedQueue\\(\\): the capacity must be >= 1\n");
}
#endif

}  // namespace
}  // namespace dqanim
