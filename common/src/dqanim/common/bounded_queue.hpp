#pragma once
/// \file
/// A fixed-capacity multi-producer, multi-consumer FIFO: push() blocks while the queue is full,
/// pop() blocks while it is empty, close() wakes everyone and makes pop() return nothing once the
/// queue has drained. The frame-output pipeline uses it so that memory stays bounded however many
/// frames are rendered.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>

#include "dqanim/common/assert.hpp"

namespace dqanim {

template <class T>
class BoundedQueue {
 public:
  /// Precondition: capacity ≥ 1.
  explicit BoundedQueue(std::size_t capacity) : capacity_(capacity) {
    DQANIM_ASSERT(capacity >= 1, "dqanim::BoundedQueue::BoundedQueue(): the capacity must be >= 1");
  }

  /// Appends `value`, waiting while the queue is full. Returns false (and drops the value) when
  /// the queue was closed.
  bool push(T value) {
    std::unique_lock lock(mutex_);
    not_full_.wait(lock, [&] { return closed_ || items_.size() < capacity_; });
    if (closed_) return false;
    items_.push_back(std::move(value));
    not_empty_.notify_one();
    return true;
  }

  /// Removes the oldest value, waiting while the queue is empty; nothing once the queue is closed
  /// and empty.
  std::optional<T> pop() {
    std::unique_lock lock(mutex_);
    not_empty_.wait(lock, [&] { return closed_ || !items_.empty(); });
    if (items_.empty()) return std::nullopt;
    T value = std::move(items_.front());
    items_.pop_front();
    not_full_.notify_one();
    return value;
  }

  /// No more pushes; pops drain what is left, then return nothing.
  void close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
    not_empty_.notify_all();
    not_full_.notify_all();
  }

  std::size_t capacity() const { return capacity_; }

 private:
  const std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable not_empty_, not_full_;
  std::deque<T> items_;
  bool closed_ = false;
};

}  // namespace dqanim
