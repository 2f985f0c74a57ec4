// Several renderers on their own threads and library copies (see render_pool.hpp).
#include "dqanim/renderer/render_pool.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <fstream>
#include <functional>
#include <mutex>
#include <sstream>
#include <string_view>
#include <thread>
#include <unordered_map>
#include <utility>
#include <vector>

#include "dqanim/policy/policy.hpp"
#include "gl_context.hpp"

namespace dqanim::renderer {

int defaultRenderPoolSize() {
  const unsigned threads = std::thread::hardware_concurrency();
  return std::clamp(static_cast<int>(threads), 1, kMaxRenderPoolSize);
}

namespace {
/// The number of kB after `key` in a /proc file of "Key:   N kB" lines, in bytes; empty when absent.
std::optional<std::uint64_t> procKilobytes(const char* file, std::string_view key) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key, 0) != 0) continue;
    std::istringstream fields(line.substr(key.size()));
    std::uint64_t kb = 0;
    if (fields >> kb) return kb * 1024;
  }
  return std::nullopt;
}
}  // namespace

MemoryFigures currentMemoryFigures() {
  MemoryFigures figures;
  if (const auto available = procKilobytes("/proc/meminfo", "MemAvailable:")) {
    figures.available_bytes = *available;
  }
  struct rlimit limit {};
  if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    const std::uint64_t used = procKilobytes("/proc/self/status", "VmSize:").value_or(0);
    const auto cap = static_cast<std::uint64_t>(limit.rlim_cur);
    figures.address_space_left_bytes = cap > used ? cap - used : 0;
  }
  return figures;
}

std::uint64_t rendererMemoryBytes(int width, int height, int samples) {
  const auto pixels = policy::saturatingProduct(static_cast<std::uint64_t>(std::max(width, 0)),
                                                static_cast<std::uint64_t>(std::max(height, 0)));
  const auto s = static_cast<std::uint64_t>(std::max(samples, 1));
  // Per pixel: 8 s (whole framebuffer) + 8 (resolve, s > 1) + 4 s (readback) + 4 + 4 (frame, PNG).
  const std::uint64_t per_pixel = 12 * s + (s > 1 ? 8 : 0) + 8;
  const std::uint64_t images = policy::saturatingProduct(pixels, per_pixel);
  return images > UINT64_MAX - kRendererBaseBytes ? UINT64_MAX : images + kRendererBaseBytes;
}

int renderersThatFit(int wanted, std::uint64_t per_renderer_bytes, const MemoryFigures& figures) {
  DQANIM_ASSERT(wanted >= 1, "dqanim::renderer::renderersThatFit(): wanted must be >= 1");
  const std::uint64_t fit = figures.usable() / std::max<std::uint64_t>(per_renderer_bytes, 1);
  return static_cast<int>(std::clamp<std::uint64_t>(fit, 1, static_cast<std::uint64_t>(wanted)));
}

namespace {

/// A thread that runs one posted job at a time. Everything a renderer does happens in jobs on
/// its worker's thread, so its GL context is only ever current there.
class Worker {
 public:
  Worker() : thread_([this] { run(); }) {}
  ~Worker() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;

  /// Queues `job` (after the one posted before, if it has not run yet) and returns at once.
  void post(std::function<void()> job) {
    std::unique_lock<std::mutex> lock(mutex_);
    idle_.wait(lock, [&] { return !job_; });
    job_ = std::move(job);
    wake_.notify_all();
  }
  /// Waits until every posted job has run. An exception a job threw (std::bad_alloc) is thrown
  /// here, on the caller's thread, instead of ending the process on the worker's.
  void wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    idle_.wait(lock, [&] { return !job_ && !running_; });
    if (failure_) std::rethrow_exception(std::exchange(failure_, nullptr));
  }
  /// wait() that drops a job's exception (for destructors).
  void waitQuietly() noexcept {
    std::unique_lock<std::mutex> lock(mutex_);
    idle_.wait(lock, [&] { return !job_ && !running_; });
    failure_ = nullptr;
  }

 private:
  void run() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return stop_ || job_; });
      if (!job_) return;  // stopping, nothing left to run
      std::function<void()> job = std::move(job_);
      job_ = nullptr;
      running_ = true;
      lock.unlock();
      std::exception_ptr failure;
      try {
        job();
      } catch (...) {
        failure = std::current_exception();
      }
      lock.lock();
      if (failure && !failure_) failure_ = failure;
      running_ = false;
      idle_.notify_all();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::function<void()> job_;
  bool running_ = false;
  bool stop_ = false;
  std::exception_ptr failure_;  // the first exception of a job, until wait() throws it
  std::thread thread_;          // last: starts after the members it uses exist
};

/// One renderer with its worker and the frame it holds.
struct Slot {
  std::unique_ptr<Worker> worker = std::make_unique<Worker>();
  std::optional<Renderer> renderer;  // created, used and destroyed on the worker's thread
  bool private_library = false;
  // The frame in flight: set by submit() before the job is posted, read back after wait().
  bool busy = false;
  Frame frame;
  RenderedFrame done;  // tag set by submit(); image, timings and bytes by the job
  Result<void> result;
};

}  // namespace

struct RenderPool::Impl {
  RenderPoolOptions options;
  std::vector<std::unique_ptr<Slot>> slots;
  std::unordered_map<std::uint32_t, Bounds> bounds;
  int requested = 1;                 // renderers asked for
  int fitting = 1;                   // renderers that fit in memory
  std::uint64_t renderer_bytes = 0;  // rendererMemoryBytes() of the options
  MemoryFigures figures;
  std::uint64_t submitted = 0;  // frames handed out
  std::uint64_t returned = 0;   // frames given back; those in between are in flight

  ~Impl() {
    for (auto& slot : slots) {
      Slot* s = slot.get();
      s->worker->waitQuietly();
      s->worker->post([s] { s->renderer.reset(); });
      s->worker->waitQuietly();
    }
  }

  Slot& slotOf(std::uint64_t sequence) {
    return *slots[static_cast<std::size_t>(sequence % slots.size())];
  }

  /// Waits for the oldest frame in flight and gives it back.
  Result<std::optional<RenderedFrame>> collectOldest() {
    if (returned == submitted) return std::optional<RenderedFrame>{};
    Slot& slot = slotOf(returned++);
    slot.worker->wait();
    slot.busy = false;
    slot.frame = Frame{};  // drop its vectors now rather than at the next submit
    if (!slot.result) return slot.result.error();
    return std::optional<RenderedFrame>(std::move(slot.done));
  }
};

Result<RenderPool> RenderPool::create(const RenderPoolOptions& options) {
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  const int requested = options.renderers > 0 ? std::min(options.renderers, kMaxRenderPoolSize)
                                              : defaultRenderPoolSize();
  impl->requested = requested;
  impl->figures = options.memory ? *options.memory : currentMemoryFigures();
  impl->renderer_bytes = rendererMemoryBytes(options.width, options.height, options.samples);
  impl->fitting = renderersThatFit(requested, impl->renderer_bytes, impl->figures);
  const int wanted = impl->fitting;
  for (int k = 0; k < wanted; ++k) {
    auto slot = std::make_unique<Slot>();
    Slot* s = slot.get();
    std::optional<Error> failure;
    // A pool of one needs no private copy; a larger one does for every renderer, so that none
    // shares a rasterizer with the others or with renderers elsewhere in the process.
    // (Builds without private copies — sanitizers — share the library: slower, but the pool's
    // logic is the same and gets tested.)
    const bool shared = wanted == 1 || !GlContext::privateLibrariesSupported();
    const GlLibrary library = shared ? GlLibrary::kShared : GlLibrary::kPrivate;
    // The pool fills the cores with renderers; each one's llvmpipe gets the cores left per
    // renderer, and rasterizes on the renderer's own thread when that is one core or less (no
    // hand-off to helper threads: 4% more frames/s with two renderers on two cores).
    const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    const int per_renderer = cores / wanted;
    const int rasterizer_threads = per_renderer <= 1 ? 0 : per_renderer;
    s->worker->post([&, s, library, rasterizer_threads] {
      auto created =
          Renderer::create(options.width, options.height, options.samples, options.backend,
                           options.antialiasing, library, rasterizer_threads);
      if (!created && k == 0 && library == GlLibrary::kPrivate) {
        // No private copy at all (e.g. dlmopen() unsupported): one renderer on the shared one.
        created = Renderer::create(options.width, options.height, options.samples, options.backend,
                                   options.antialiasing, GlLibrary::kShared);
        if (created) s->private_library = false;
      } else {
        s->private_library = library == GlLibrary::kPrivate;
      }
      if (!created) {
        failure = created.error();
        return;
      }
      s->renderer.emplace(std::move(*created));
      if (wanted > 1) s->renderer->setReadbackThreads(1);  // the pool already fills the cores
    });
    s->worker->wait();
    if (failure) {
      if (k == 0) return *failure;
      break;  // no further private copy: work with the renderers there are
    }
    // A shared first renderer means no private copy could be had: one renderer it is (unless
    // the build has none at all).
    const bool stop = !s->private_library && library == GlLibrary::kPrivate;
    impl->slots.push_back(std::move(slot));
    if (stop) break;
  }
  return RenderPool(std::move(impl));
}

RenderPool::RenderPool(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RenderPool::RenderPool(RenderPool&&) noexcept = default;
RenderPool& RenderPool::operator=(RenderPool&&) noexcept = default;
RenderPool::~RenderPool() = default;

Result<MeshHandle> RenderPool::addMesh(const Mesh& mesh) {
  std::vector<Result<MeshHandle>> handles(impl_->slots.size(), MeshHandle{});
  for (std::size_t k = 0; k < impl_->slots.size(); ++k) {
    Slot* s = impl_->slots[k].get();
    s->worker->post([s, &mesh, &out = handles[k]] { out = s->renderer->addMesh(mesh); });
  }
  for (auto& slot : impl_->slots) slot->worker->wait();
  for (const auto& handle : handles) {
    if (!handle) return handle.error();
  }
  // Every renderer numbers its meshes in upload order, so the handles agree.
  for (const auto& handle : handles) {
    if (!(*handle == *handles.front())) {
      return Error{"the renderers of the pool gave one mesh different handles"};
    }
  }
  impl_->bounds[handles.front()->id] = mesh.bounds();
  return *handles.front();
}

Bounds RenderPool::meshBounds(MeshHandle handle) const {
  auto it = impl_->bounds.find(handle.id);
  return it == impl_->bounds.end() ? Bounds{} : it->second;
}

Result<std::optional<RenderedFrame>> RenderPool::submit(std::uint64_t tag, Frame frame,
                                                        image::Image image) {
  std::optional<RenderedFrame> finished;
  Result<void> status;
  Slot& slot = impl_->slotOf(impl_->submitted);
  if (slot.busy) {
    // Its earlier frame is the oldest in flight (frames go round the slots in order).
    auto oldest = impl_->collectOldest();
    if (oldest) {
      finished = std::move(*oldest);
    } else {
      status = oldest.error();
    }
  }
  slot.busy = true;
  slot.frame = std::move(frame);
  slot.done = RenderedFrame{};
  slot.done.tag = tag;
  slot.done.image = std::move(image);
  ++impl_->submitted;
  Slot* s = &slot;
  const RenderPoolOptions* options = &impl_->options;
  s->worker->post([s, options] {
    s->result = s->renderer->renderInto(s->frame, s->done.image, options->format);
    s->done.timings = s->renderer->lastTimings();
    if (s->result && options->after_render) {
      const auto t0 = std::chrono::steady_clock::now();
      s->result = options->after_render(s->done);
      s->done.after_render_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
  });
  if (!status) return status.error();
  return finished;
}

Result<std::optional<RenderedFrame>> RenderPool::next() { return impl_->collectOldest(); }

int RenderPool::renderers() const { return static_cast<int>(impl_->slots.size()); }
int RenderPool::requestedRenderers() const { return impl_->requested; }
int RenderPool::renderersFittingMemory() const { return impl_->fitting; }
std::uint64_t RenderPool::rendererBytes() const { return impl_->renderer_bytes; }
const MemoryFigures& RenderPool::memoryFigures() const { return impl_->figures; }
int RenderPool::privateLibraries() const {
  return static_cast<int>(std::count_if(impl_->slots.begin(), impl_->slots.end(),
                                        [](const auto& s) { return s->private_library; }));
}
int RenderPool::width() const { return impl_->slots.front()->renderer->width(); }
int RenderPool::height() const { return impl_->slots.front()->renderer->height(); }
int RenderPool::samples() const { return impl_->slots.front()->renderer->samples(); }
GlBackend RenderPool::backend() const { return impl_->slots.front()->renderer->backend(); }
const std::string& RenderPool::glDescription() const {
  return impl_->slots.front()->renderer->glDescription();
}

}  // namespace dqanim::renderer
