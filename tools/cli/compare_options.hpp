#pragma once
/// \file
/// The bound options of `dqanim diff` (--metric, --max-delta, --mean-delta, --max-pixels,
/// --threshold, --min-ssim, --ignore-aa) on the command line; the library reads and checks them
/// (image/bound_options.hpp), also in golden manifests, so that a bound means the same there.

#include <CLI/CLI.hpp>

#include "dqanim/image/bound_options.hpp"

namespace dqanim::cli {

/// Adds the bound options to `app`, storing into `args` (which must outlive the parse); then
/// image::compareOptions(args) checks them against each other.
void addBoundOptions(CLI::App& app, image::BoundArguments& args);

}  // namespace dqanim::cli
