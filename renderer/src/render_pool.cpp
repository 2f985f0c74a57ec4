// Several renderers on their own threads and library copies (see render_pool.hpp).
#include "dqanim/renderer/render_pool.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <exception>
#include <fstream>
#include <functional>
#include <memory>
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

/// Where a slot's renderer is in its life.
enum class SlotState { kStarting, kReady, kFailed };

/// One renderer with its worker and the frame it holds.
struct Slot {
  std::unique_ptr<Worker> worker = std::make_unique<Worker>();
  std::optional<Renderer> renderer;          // created, used and destroyed on the worker's thread
  std::atomic<bool> private_library{false};  // written by the creation job
  /// Set by the creation job, on the worker's thread, as its last step.
  std::atomic<SlotState> state{SlotState::kStarting};
  /// In the rotation (the pool's thread only): ready, and given the meshes added meanwhile.
  bool active = false;
  // The frame in flight: set by submit() before the job is posted, read back after wait().
  bool busy = false;
  DrawList frame;
  RenderedFrame done;  // tag set by submit(); image, timings and bytes by the job
  Result<void> result;
};

/// Makes the renderer of `s` (a job on its worker's thread).
void createRenderer(Slot& s, const RenderPoolOptions& options, GlLibrary library,
                    int rasterizer_threads, bool in_pool, std::optional<Error>& failure) {
  auto created = Renderer::create(options.width, options.height, options.samples, options.backend,
                                  options.antialiasing, library, rasterizer_threads);
  s.private_library = created && library == GlLibrary::kPrivate;
  if (!created) {
    failure = created.error();
    s.state.store(SlotState::kFailed, std::memory_order_release);
    return;
  }
  s.renderer.emplace(std::move(*created));
  if (in_pool) s.renderer->setReadbackThreads(1);  // the pool already fills the cores
  s.state.store(SlotState::kReady, std::memory_order_release);
}

/// llvmpipe's threads for each of `renderers` renderers: the cores left per renderer, or 0 (draw
/// on the renderer's own thread, no hand-off to helper threads: 4% more frames/s with two
/// renderers on two cores) when that is one core or less.
int rasterizerThreads(int renderers) {
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const int per_renderer = cores / renderers;
  return per_renderer <= 1 ? 0 : per_renderer;
}

/// A mesh the pool was given and the handle every renderer must give it.
struct AddedMesh {
  std::shared_ptr<const Mesh> mesh;
  MeshHandle handle;
};

}  // namespace

int usefulRenderers(int wanted, int frames, int width, int height, int samples) {
  DQANIM_ASSERT(wanted >= 1, "dqanim::renderer::usefulRenderers(): wanted must be >= 1");
  if (frames <= 0) return wanted;
  const double work = static_cast<double>(frames) * std::max(width, 1) * std::max(height, 1) *
                      std::max(samples, 1) * kSecondsPerSample;
  const double extra = std::floor(work / (kStartUpsBeforeAnotherRenderer * kRendererStartSeconds));
  return static_cast<int>(std::clamp(1.0 + extra, 1.0, static_cast<double>(wanted)));
}

namespace {
/// The runnable threads of the machine now (/proc/stat `procs_running`), or -1.
int runnableThreads() {
  std::ifstream in("/proc/stat");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("procs_running ", 0) == 0) return std::atoi(line.c_str() + 14);
  }
  return -1;
}
}  // namespace

int freeCores() {
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  int busy = cores;
  for (int sample = 0; sample < 3; ++sample) {
    if (sample > 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    const int running = runnableThreads();
    if (running < 0) return cores;
    busy = std::min(busy, running - 1);  // the caller is running too
  }
  return std::clamp(cores - busy, 1, cores);
}

int defaultRenderers(int frames, int width, int height, int samples, int free_cores) {
  const int by_work = usefulRenderers(defaultRenderPoolSize(), frames, width, height, samples);
  return std::clamp(free_cores, 1, by_work);
}

int defaultRenderers(int frames, int width, int height, int samples) {
  return defaultRenderers(frames, width, height, samples, freeCores());
}

struct RenderPool::Impl {
  RenderPoolOptions options;
  std::vector<std::unique_ptr<Slot>> slots;  // [0] active from create() on; others may start
  std::deque<Slot*> in_flight;               // the frames not yet returned, oldest first
  std::size_t turn = 0;                      // where the search for an idle renderer starts
  /// Every mesh added while a renderer was still starting, for it to catch up on.
  std::vector<AddedMesh> added;
  std::unordered_map<std::uint32_t, Bounds> bounds;
  int requested = 1;                 // renderers asked for
  int fitting = 1;                   // renderers that fit in memory
  std::uint64_t renderer_bytes = 0;  // rendererMemoryBytes() of the options
  MemoryFigures figures;

  ~Impl() {
    for (auto& slot : slots) {
      Slot* s = slot.get();
      s->worker->waitQuietly();
      s->worker->post([s] { s->renderer.reset(); });
      s->worker->waitQuietly();
    }
  }

  bool starting(const Slot& s) const {
    return !s.active && s.state.load(std::memory_order_acquire) == SlotState::kStarting;
  }
  /// Not in the rotation yet but may join it: starting, or ready and not promoted. A renderer
  /// that became ready while a mesh was uploading must still be given that mesh (checking
  /// starting() alone after the upload lost it, and the next promotion failed on mismatched
  /// handles).
  bool pending(const Slot& s) const {
    if (s.active) return false;
    const SlotState state = s.state.load(std::memory_order_acquire);
    return state == SlotState::kStarting || state == SlotState::kReady;
  }

  /// Puts the slots whose renderer finished starting into the rotation, after uploading the
  /// meshes added meanwhile (in order, so that their handles agree with the others'). A renderer
  /// that gives another handle is left out.
  void promoteStarted() {
    for (auto& slot : slots) {
      Slot& s = *slot;
      if (s.active || s.state.load(std::memory_order_acquire) != SlotState::kReady) continue;
      s.worker->waitQuietly();
      bool agreed = true;
      s.worker->post([&] {
        for (const AddedMesh& m : added) {
          auto handle = s.renderer->addMesh(*m.mesh);
          if (!handle || !(*handle == m.handle)) agreed = false;
        }
      });
      s.worker->waitQuietly();
      if (!agreed) {
        s.state.store(SlotState::kFailed, std::memory_order_release);
        continue;
      }
      s.active = true;
    }
    if (std::none_of(slots.begin(), slots.end(), [&](const auto& s) { return starting(*s); })) {
      added.clear();  // nobody left to catch up
    }
  }

  /// An active renderer without a frame, taking turns; nullptr when all are busy.
  Slot* idleSlot() {
    for (std::size_t k = 0; k < slots.size(); ++k) {
      Slot& s = *slots[(turn + k) % slots.size()];
      if (s.active && !s.busy) {
        turn = (turn + k + 1) % slots.size();
        return &s;
      }
    }
    return nullptr;
  }

  /// Waits for the oldest frame in flight and gives it back.
  Result<std::optional<RenderedFrame>> collectOldest() {
    if (in_flight.empty()) return std::optional<RenderedFrame>{};
    Slot& slot = *in_flight.front();
    in_flight.pop_front();
    slot.worker->wait();
    slot.busy = false;
    slot.frame = DrawList{};  // drop its vectors now rather than at the next submit
    if (!slot.result) return slot.result.error();
    return std::optional<RenderedFrame>(std::move(slot.done));
  }

  /// The first renderer, ready when this returns. Errors: it cannot be created.
  Result<void> startFirst(int wanted);
  /// Renderers 2 … wanted, started on their own threads without waiting.
  void startOthers(int wanted);
};

Result<void> RenderPool::Impl::startFirst(int wanted) {
  // A pool of one needs no private copy; a larger one does for every renderer, so that none
  // shares a rasterizer with the others or with renderers elsewhere in the process.
  // (Builds without private copies — sanitizers — share the library: slower, but the pool's
  // logic is the same and gets tested.)
  const bool shared = wanted == 1 || !GlContext::privateLibrariesSupported();
  const GlLibrary library = shared ? GlLibrary::kShared : GlLibrary::kPrivate;
  auto slot = std::make_unique<Slot>();
  Slot* s = slot.get();
  std::optional<Error> failure;
  s->worker->post([&, s] {
    createRenderer(*s, options, library, rasterizerThreads(wanted), wanted > 1, failure);
    if (failure && library == GlLibrary::kPrivate) {
      // No private copy at all (e.g. dlmopen() unsupported): one renderer on the shared one.
      failure.reset();
      s->state.store(SlotState::kStarting);
      createRenderer(*s, options, GlLibrary::kShared, -1, false, failure);
    }
  });
  s->worker->wait();
  if (failure) return *failure;
  s->active = true;
  slots.push_back(std::move(slot));
  return {};
}

void RenderPool::Impl::startOthers(int wanted) {
  // A shared first renderer means no private copy could be had: one renderer it is (unless the
  // build has none at all).
  if (!slots.front()->private_library && GlContext::privateLibrariesSupported()) return;
  const bool shared = !GlContext::privateLibrariesSupported();
  for (int k = 1; k < wanted; ++k) {
    auto slot = std::make_unique<Slot>();
    Slot* s = slot.get();
    s->worker->post([this, s, shared, wanted] {
      std::optional<Error> failure;  // a renderer that cannot start is left out
      createRenderer(*s, options, shared ? GlLibrary::kShared : GlLibrary::kPrivate,
                     rasterizerThreads(wanted), true, failure);
    });
    slots.push_back(std::move(slot));
  }
}

Result<RenderPool> RenderPool::create(const RenderPoolOptions& options) {
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  const int requested = options.renderers > 0 ? std::min(options.renderers, kMaxRenderPoolSize)
                                              : defaultRenderers(options.frames, options.width,
                                                                 options.height, options.samples);
  impl->requested = requested;
  impl->figures = options.memory ? *options.memory : currentMemoryFigures();
  impl->renderer_bytes = rendererMemoryBytes(options.width, options.height, options.samples);
  impl->fitting = renderersThatFit(requested, impl->renderer_bytes, impl->figures);
  if (auto ok = impl->startFirst(impl->fitting); !ok) return ok.error();
  impl->startOthers(impl->fitting);
  return RenderPool(std::move(impl));
}

RenderPool::RenderPool(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RenderPool::RenderPool(RenderPool&&) noexcept = default;
RenderPool& RenderPool::operator=(RenderPool&&) noexcept = default;
RenderPool::~RenderPool() = default;

Result<MeshHandle> RenderPool::addMesh(const Mesh& mesh) {
  impl_->promoteStarted();
  std::vector<Slot*> active;
  for (auto& slot : impl_->slots) {
    if (slot->active) active.push_back(slot.get());
  }
  std::vector<Result<MeshHandle>> handles(active.size(), MeshHandle{});
  for (std::size_t k = 0; k < active.size(); ++k) {
    Slot* s = active[k];
    s->worker->post([s, &mesh, &out = handles[k]] { out = s->renderer->addMesh(mesh); });
  }
  for (Slot* s : active) s->worker->wait();
  for (const auto& handle : handles) {
    if (!handle) return handle.error();
  }
  // Every renderer numbers its meshes in upload order, so the handles agree.
  for (const auto& handle : handles) {
    if (!(*handle == *handles.front())) {
      return Error{"the renderers of the pool gave one mesh different handles"};
    }
  }
  if (std::any_of(impl_->slots.begin(), impl_->slots.end(),
                  [&](const auto& s) { return impl_->pending(*s); })) {
    impl_->added.push_back({std::make_shared<const Mesh>(mesh), *handles.front()});
  }
  impl_->bounds[handles.front()->id] = mesh.bounds();
  return *handles.front();
}

void RenderPool::removeMesh(MeshHandle handle) {
  waitUntilStarted();  // so that no renderer catches up on the mesh later
  for (auto& slot : impl_->slots) {
    Slot* s = slot.get();
    if (!s->active) continue;
    s->worker->post([s, handle] { s->renderer->removeMesh(handle); });
    s->worker->wait();
  }
  impl_->bounds.erase(handle.id);
}

void RenderPool::setAfterRender(std::function<Result<void>(RenderedFrame&)> after_render) {
  impl_->options.after_render = std::move(after_render);
}

Bounds RenderPool::meshBounds(MeshHandle handle) const {
  auto it = impl_->bounds.find(handle.id);
  return it == impl_->bounds.end() ? Bounds{} : it->second;
}

Result<std::optional<RenderedFrame>> RenderPool::submit(std::uint64_t tag, DrawList frame,
                                                        image::Image image) {
  std::optional<RenderedFrame> finished;
  Result<void> status;
  impl_->promoteStarted();
  Slot* slot = impl_->idleSlot();
  if (slot == nullptr) {
    // Every ready renderer holds a frame: the oldest one's renderer takes this one.
    Slot* oldest_slot = impl_->in_flight.front();
    auto oldest = impl_->collectOldest();
    if (oldest) {
      finished = std::move(*oldest);
    } else {
      status = oldest.error();
    }
    slot = oldest_slot;
  }
  slot->busy = true;
  slot->frame = std::move(frame);
  slot->done = RenderedFrame{};
  slot->done.tag = tag;
  slot->done.image = std::move(image);
  impl_->in_flight.push_back(slot);
  Slot* s = slot;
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

void RenderPool::waitUntilStarted() {
  for (auto& slot : impl_->slots) {
    if (!slot->active && !slot->busy) slot->worker->waitQuietly();
  }
  impl_->promoteStarted();
}

int RenderPool::renderers() const {
  return static_cast<int>(
      std::count_if(impl_->slots.begin(), impl_->slots.end(), [](const auto& s) {
        return s->state.load(std::memory_order_acquire) != SlotState::kFailed;
      }));
}
const StartupTimings& RenderPool::startupTimings() const {
  return impl_->slots.front()->renderer->startupTimings();
}
int RenderPool::requestedRenderers() const { return impl_->requested; }
int RenderPool::renderersFittingMemory() const { return impl_->fitting; }
std::uint64_t RenderPool::rendererBytes() const { return impl_->renderer_bytes; }
const MemoryFigures& RenderPool::memoryFigures() const { return impl_->figures; }
int RenderPool::privateLibraries() const {
  return static_cast<int>(std::count_if(impl_->slots.begin(), impl_->slots.end(),
                                        [](const auto& s) { return s->private_library.load(); }));
}
int RenderPool::width() const { return impl_->slots.front()->renderer->width(); }
int RenderPool::height() const { return impl_->slots.front()->renderer->height(); }
int RenderPool::samples() const { return impl_->slots.front()->renderer->samples(); }
GlBackend RenderPool::backend() const { return impl_->slots.front()->renderer->backend(); }
const std::string& RenderPool::glDescription() const {
  return impl_->slots.front()->renderer->glDescription();
}

}  // namespace dqanim::renderer
