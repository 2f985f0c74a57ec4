#pragma once
/// \file
/// The frame-output pipeline: rendered images go through a bounded queue to worker threads that
/// encode them as PNG (dqanim/image/png.hpp) and write each one atomically (temporary name in
/// the same directory, then rename; common/atomic_file.hpp) as `frame_0000.png`, `frame_0001.png`,
/// … — four digits, more when the frame count needs them. Encoding overlaps with rendering; at
/// most `queue_capacity` frames wait and one per worker is being encoded, so memory does not grow
/// with the number of frames. The same images and options give the same bytes (the encoder writes
/// no time stamps).
///
/// Typical use (the render loop of a command):
///   auto writer = FrameWriter::create({.directory = out, .frame_count = n});
///   for (int i = 0; i < n; ++i) {
///     Image image = writer->takeRecycledImage();       // reuses a buffer the workers finished with
///     renderer.renderInto(frameAt(i), image);
///     if (auto ok = writer->submit(i, std::move(image)); !ok) return ok.error();
///   }
///   if (auto ok = writer->finish(); !ok) return ok.error();
///
/// Threading: submit(), takeRecycledImage() and finish() are called from one thread (the render
/// thread); the workers are internal.

#include <filesystem>
#include <memory>
#include <string>

#include "dqanim/common/atomic_file.hpp"
#include "dqanim/common/result.hpp"
#include "dqanim/image/image.hpp"
#include "dqanim/image/png.hpp"

namespace dqanim::image {

struct FrameWriterOptions {
  std::filesystem::path directory;  ///< created (with parents) when missing
  int frame_count = 0;     ///< how many frames the sequence has; sets the name width (≥ 4 digits)
  int threads = 0;         ///< encoding threads; 0 = one less than the hardware threads, at least 1
  int queue_capacity = 0;  ///< frames that may wait for a worker; 0 = 2 × threads
  /// Encoder settings. Frames default to the run compressor (PngCompressor::kRuns): on the
  /// reference frame 3.5× faster than zlib level 3 for 2.5× the bytes (docs/performance.md).
  PngEncodeOptions png{.compressor = PngCompressor::kRuns};
  /// false: submitted frames are dropped, nothing is encoded or written (`--no-write`, to
  /// measure the render alone).
  bool write = true;
  /// The write(2) of each frame's bytes (common/atomic_file.hpp: WriteCall); write(2) itself when
  /// empty.
  /// A test seam: the tests of a full disk fail a chosen frame's write with ENOSPC.
  WriteCall write_call;
};

/// Seconds spent per stage, summed over all frames (encode and write are summed over the worker
/// threads, so with several workers they can exceed the wall time).
struct FrameOutputTimings {
  double encode_s = 0.0;      ///< encodePng()
  double write_s = 0.0;       ///< writeFileAtomically()
  double queue_wait_s = 0.0;  ///< time submit() blocked on a full queue (the render thread waited)
  int frames = 0;             ///< frames written
  std::uint64_t bytes = 0;    ///< PNG bytes written
};

class FrameWriter {
 public:
  /// Starts the workers. Errors: the directory cannot be created, or it exists as a file.
  static Result<FrameWriter> create(const FrameWriterOptions& options);

  FrameWriter(FrameWriter&&) noexcept;
  FrameWriter& operator=(FrameWriter&&) noexcept;
  /// Finishes (as finish(), dropping its result) if finish() was not called.
  ~FrameWriter();

  /// The file name of frame `index` in a sequence of `frame_count`: `frame_%04d.png`, with as
  /// many digits as frame_count − 1 has when that is more than four. Precondition: index ≥ 0.
  static std::string frameName(int index, int frame_count);

  /// Queues frame `index` for encoding and writing, waiting while the queue is full. Returns the
  /// first error a worker met so far (then nothing more is written), naming the file.
  Result<void> submit(int index, Image image);

  /// Queues frame `index` already encoded (`png`, which took `encode_s` seconds, e.g. on a
  /// RenderPool thread: RenderPoolOptions::after_render) for writing only. As submit() otherwise.
  Result<void> submitEncoded(int index, std::vector<std::uint8_t> png, double encode_s = 0.0);

  /// An image buffer a worker has finished with (or an empty Image): pass it to
  /// Renderer::renderInto() to avoid a fresh allocation per frame.
  Image takeRecycledImage();

  /// Waits until every queued frame is written and stops the workers. Returns the first error.
  /// Further submits fail.
  Result<void> finish();

  /// Stage times so far (complete after finish()).
  FrameOutputTimings timings() const;
  /// The options in force (threads and capacity resolved).
  const FrameWriterOptions& options() const;

  struct Impl;

 private:
  explicit FrameWriter(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace dqanim::image
