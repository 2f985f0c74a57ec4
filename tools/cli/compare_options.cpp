// The bound options of image comparisons on the command line (see compare_options.hpp).
#include "cli/compare_options.hpp"

namespace dqanim::cli {

void addBoundOptions(CLI::App& app, image::BoundArguments& args) {
  app.add_option("--max-delta", args.max_delta, "largest allowed per-pixel delta (0-255)")
      ->check(CLI::Range(0, image::kMaxChannelDelta));
  app.add_option("--mean-delta", args.mean_delta, "largest allowed mean delta (0-255)")
      ->check(CLI::Range(0.0, double{image::kMaxChannelDelta}));
  app.add_option("--max-pixels", args.max_pixels,
                 "most pixels allowed over the threshold: a count N or a percentage P%");
  app.add_option("--threshold", args.threshold,
                 "a pixel differs above this: channel delta 0-255 (default 0), or with "
                 "--metric yiq YIQ distance 0-1 (default 0.1)");
  app.add_option("--metric", args.metric,
                 "what decides a pixel or an image differs: delta (default), yiq or ssim");
  app.add_option("--min-ssim", args.min_ssim,
                 "with --metric ssim: smallest allowed mean SSIM (-1 to 1, default 0.99)");
  app.add_flag("--ignore-aa", args.ignore_aa,
               "skip pixels that differ only because an anti-aliased edge moved");
}

}  // namespace dqanim::cli
