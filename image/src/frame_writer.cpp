// Worker-thread PNG encoding and atomic frame writes (see frame_writer.hpp).
#include "dqanim/image/frame_writer.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <new>
#include <optional>
#include <system_error>
#include <thread>
#include <vector>

#include "dqanim/common/atomic_file.hpp"
#include "dqanim/common/bounded_queue.hpp"

namespace dqanim::image {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

struct Job {
  int index = 0;
  Image image;
  std::optional<std::vector<std::uint8_t>> encoded;  // already a PNG: only written
};

}  // namespace

struct FrameWriter::Impl {
  FrameWriterOptions options;
  BoundedQueue<Job> queue;
  std::vector<std::thread> workers;
  mutable std::mutex mutex;  // guards everything below
  std::optional<Error> first_error;
  FrameOutputTimings timings;
  std::vector<Image> recycled;  // at most capacity + threads buffers
  bool finished = false;

  Impl(const FrameWriterOptions& o, std::size_t capacity) : options(o), queue(capacity) {}

  void work() {
    while (std::optional<Job> job = queue.pop()) {
      {
        std::lock_guard lock(mutex);
        if (first_error) continue;  // drain without writing after a failure
      }
      const std::filesystem::path path =
          options.directory / frameName(job->index, options.frame_count);
      const Clock::time_point t0 = Clock::now();
      // An allocation failure on this thread would end the process (std::terminate): it becomes
      // the frame's error.
      Result<std::vector<std::uint8_t>> png = Error{"out of memory encoding the frame"};
      try {
        png = job->encoded ? std::move(*job->encoded) : encodePng(job->image, options.png);
      } catch (const std::bad_alloc&) {
      }
      const Clock::time_point t1 = Clock::now();
      Result<void> written;
      try {
        if (png) written = writeFileAtomically(path, *png, options.write_call);
      } catch (const std::bad_alloc&) {
        written = Error{path.string() + ": out of memory writing the frame"};
      }
      const Clock::time_point t2 = Clock::now();
      std::lock_guard lock(mutex);
      timings.encode_s += seconds(t0, t1);
      timings.write_s += seconds(t1, t2);
      if (!png) {
        if (!first_error) first_error = Error{path.string() + ": " + png.error().message};
      } else if (!written) {
        if (!first_error) first_error = written.error();
      } else {
        ++timings.frames;
        timings.bytes += png->size();
      }
      if (!job->encoded && recycled.size() < queue.capacity() + workers.size()) {
        recycled.push_back(std::move(job->image));
      }
    }
  }

  Result<void> stop() {
    if (!finished) {
      finished = true;
      queue.close();
      for (std::thread& t : workers) t.join();
    }
    std::lock_guard lock(mutex);
    if (first_error) return *first_error;
    return {};
  }
};

Result<FrameWriter> FrameWriter::create(const FrameWriterOptions& options) {
  FrameWriterOptions o = options;
  if (o.threads <= 0) {
    o.threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) - 1);
  }
  if (o.queue_capacity <= 0) o.queue_capacity = 2 * o.threads;
  if (o.write) {
    std::error_code ec;
    std::filesystem::create_directories(o.directory, ec);
    if (!std::filesystem::is_directory(o.directory)) {
      return Error{o.directory.string() + ": cannot create the frame directory" +
                   (ec ? ": " + ec.message() : std::string(": a file of that name exists"))};
    }
  }
  auto impl = std::make_unique<Impl>(o, static_cast<std::size_t>(o.queue_capacity));
  if (o.write) {
    for (int i = 0; i < o.threads; ++i) impl->workers.emplace_back([p = impl.get()] { p->work(); });
  }
  return FrameWriter(std::move(impl));
}

FrameWriter::FrameWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
FrameWriter::FrameWriter(FrameWriter&&) noexcept = default;
FrameWriter& FrameWriter::operator=(FrameWriter&&) noexcept = default;
FrameWriter::~FrameWriter() {
  if (impl_) (void)impl_->stop();
}

std::string FrameWriter::frameName(int index, int frame_count) {
  DQANIM_ASSERT(index >= 0, "dqanim::image::FrameWriter::frameName(): the index must be >= 0");
  int digits = 4;
  for (long long limit = 10000; limit < frame_count; limit *= 10) ++digits;
  std::string number = std::to_string(index);
  if (number.size() < static_cast<std::size_t>(digits)) {
    number.insert(0, static_cast<std::size_t>(digits) - number.size(), '0');
  }
  return "frame_" + number + ".png";
}

Result<void> FrameWriter::submit(int index, Image image) {
  {
    std::lock_guard lock(impl_->mutex);
    if (impl_->first_error) return *impl_->first_error;
  }
  if (impl_->finished) return Error{"the frame writer was already finished"};
  if (!impl_->options.write) {
    std::lock_guard lock(impl_->mutex);
    if (impl_->recycled.empty()) impl_->recycled.push_back(std::move(image));
    return {};
  }
  const Clock::time_point t0 = Clock::now();
  impl_->queue.push(Job{index, std::move(image), std::nullopt});
  const double waited = seconds(t0, Clock::now());
  std::lock_guard lock(impl_->mutex);
  impl_->timings.queue_wait_s += waited;
  return {};
}

Result<void> FrameWriter::submitEncoded(int index, std::vector<std::uint8_t> png, double encode_s) {
  {
    std::lock_guard lock(impl_->mutex);
    if (impl_->first_error) return *impl_->first_error;
    impl_->timings.encode_s += encode_s;
  }
  if (impl_->finished) return Error{"the frame writer was already finished"};
  if (!impl_->options.write) return {};
  const Clock::time_point t0 = Clock::now();
  impl_->queue.push(Job{index, Image(), std::move(png)});
  const double waited = seconds(t0, Clock::now());
  std::lock_guard lock(impl_->mutex);
  impl_->timings.queue_wait_s += waited;
  return {};
}

Image FrameWriter::takeRecycledImage() {
  std::lock_guard lock(impl_->mutex);
  if (impl_->recycled.empty()) return Image();
  Image image = std::move(impl_->recycled.back());
  impl_->recycled.pop_back();
  return image;
}

Result<void> FrameWriter::finish() { return impl_->stop(); }

FrameOutputTimings FrameWriter::timings() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->timings;
}

const FrameWriterOptions& FrameWriter::options() const { return impl_->options; }

}  // namespace dqanim::image
