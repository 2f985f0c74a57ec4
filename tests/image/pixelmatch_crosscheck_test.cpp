// `--metric yiq` against pixelmatch 7.2 itself: for pairs of images the project makes (golden
// frames with moved bodies, colour shifts, edges moved by a pixel, translucent versions, noise
// around the thresholds), the count of differing pixels of dqanim::image::countYiqDifferences
// and of `dqanim diff --metric yiq --json` must equal pixelmatch's exactly, for several
// thresholds, with and without anti-aliasing detection (--ignore-aa = includeAA: false).
//
// pixelmatch and pngjs run under BUILD/npm/node from BUILD/npm/node_modules, installed by
// tools/install-npm-peers.sh (`tools/dqanim test` runs it; support/npm_peers.hpp); without them
// the tests skip, which tests/allowed-skips.txt does not allow.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <charconv>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "dqanim/image/perceptual_metrics.hpp"
#include "dqanim/image/png.hpp"
#include "image/image_test_support.hpp"
#include "support/npm_peers.hpp"
#include "support/run_cli.hpp"

namespace dqanim::image {
namespace {

namespace fs = std::filesystem;

const fs::path kModules = DQANIM_NPM_MODULES;
const fs::path kSource = DQANIM_SOURCE_DIR;
const std::vector<std::string> kThresholds = {"0", "0.01", "0.05", "0.1", "0.2", "0.5"};

#define SKIP_WITHOUT_PIXELMATCH()                                                         \
  do {                                                                                    \
    if (const std::string why = test::npmPeersMissing(kModules, {"pixelmatch", "pngjs"}); \
        !why.empty()) {                                                                   \
      GTEST_SKIP() << why;                                                                \
    }                                                                                     \
  } while (false)

double parseThreshold(const std::string& text) {
  double value = 0;
  std::from_chars(text.data(), text.data() + text.size(), value);
  return value;
}

Image golden(const std::string& scene, const std::string& frame) {
  auto image = readPng(kSource / "tests" / "golden" / scene / (frame + ".png"));
  EXPECT_TRUE(image.ok()) << image.error().message;
  return image.ok() ? *image : Image();
}

/// Every channel + amount (saturating): a colour shift.
Image shifted(Image image, int amount) {
  for (std::uint8_t& v : image.pixels)
    v = static_cast<std::uint8_t>(std::clamp(v + amount, 0, 255));
  return image;
}

/// The image moved right by one pixel (the first column repeated): every edge moves.
Image movedRight(const Image& image) {
  Image out = image;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 1; x < image.width; ++x) {
      std::copy_n(image.pixel(x - 1, y), image.channels, out.pixel(x, y));
    }
  }
  return out;
}

/// RGBA with alpha falling from 255 on the left to `min_alpha` on the right, so that translucent
/// pixels are blended over pixelmatch's checkerboard.
Image translucent(const Image& image, int min_alpha) {
  Image out(image.width, image.height, 4);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      std::uint8_t* q = out.pixel(x, y);
      for (int c = 0; c < 3; ++c) q[c] = p[image.channels == 1 ? 0 : c];
      q[3] = static_cast<std::uint8_t>(255 - (255 - min_alpha) * x / std::max(1, image.width - 1));
    }
  }
  return out;
}

/// `image` with every byte moved by a pseudo-random −range … +range (fixed seed), so that many
/// pixels lie near each threshold.
Image noisy(Image image, int range, std::uint32_t seed) {
  for (std::uint8_t& v : image.pixels) {
    seed = seed * 1664525u + 1013904223u;
    const int step = static_cast<int>((seed >> 16) % static_cast<std::uint32_t>(2 * range + 1));
    v = static_cast<std::uint8_t>(std::clamp(v + step - range, 0, 255));
  }
  return image;
}

struct Pair {
  std::string name;
  Image expected, actual;
};

std::vector<Pair> projectPairs() {
  std::vector<Pair> pairs;
  for (const char* scene :
       {"helix_cube", "bennett_6_24", "parent_child", "interpolation_compare"}) {
    const fs::path dir = kSource / "tests" / "golden" / scene;
    std::vector<std::string> frames;
    for (const auto& entry : fs::directory_iterator(dir)) frames.push_back(entry.path().stem());
    std::sort(frames.begin(), frames.end());
    const Image first = golden(scene, frames.front()), last = golden(scene, frames.back());
    pairs.push_back({std::string(scene) + " moved bodies", first, last});
    pairs.push_back({std::string(scene) + " colour +3", first, shifted(first, 3)});
    pairs.push_back({std::string(scene) + " edges moved", first, movedRight(first)});
    pairs.push_back(
        {std::string(scene) + " translucent moved", translucent(first, 0), translucent(last, 0)});
  }
  const Image helix = golden("helix_cube", "frame_0000");
  pairs.push_back(
      {"translucent colour -4", translucent(helix, 40), translucent(shifted(helix, -4), 40)});
  pairs.push_back({"noise 12", helix, noisy(helix, 12, 20261217)});
  pairs.push_back(
      {"translucent noise 30", translucent(helix, 0), noisy(translucent(helix, 0), 30, 42)});
  pairs.push_back({"random RGBA noise 6", test::randomImage(97, 61, 4, 5),
                   noisy(test::randomImage(97, 61, 4, 5), 6, 99)});
  return pairs;
}

/// One pixelmatch call: its threshold (as given to both programs), includeAA and return value.
struct PixelmatchCount {
  std::string threshold;
  bool include_aa = false;
  std::uint64_t count = 0;
};

struct PixelmatchResult {
  std::string version;
  std::vector<PixelmatchCount> counts;
};

/// The lines of pixelmatch_count.mjs: "pixelmatch VERSION", then "T INCLUDE_AA COUNT" each.
PixelmatchResult parsePixelmatchOutput(const std::string& text) {
  PixelmatchResult result;
  std::istringstream in(text);
  std::string word;
  in >> word >> result.version;
  PixelmatchCount c;
  std::string include_aa;
  while (in >> c.threshold >> include_aa >> c.count) {
    c.include_aa = include_aa == "true";
    result.counts.push_back(c);
  }
  return result;
}

class PixelmatchCrossCheck : public ::testing::Test {
 protected:
  /// pixelmatch's counts for the pair, written to the PNG files a and b first.
  PixelmatchResult pixelmatchCounts(const Pair& pair, const fs::path& a, const fs::path& b) {
    EXPECT_TRUE(writePng(a, pair.expected).ok());
    EXPECT_TRUE(writePng(b, pair.actual).ok());
    std::vector<std::string> args = {
        (kSource / "tests" / "image" / "peers" / "pixelmatch_count.mjs").string(),
        kModules.string(), a.string(), b.string()};
    args.insert(args.end(), kThresholds.begin(), kThresholds.end());
    const test::CliRun run =
        test::runProgram(test::npmPeersNode(kModules), args, {.time_limit_s = 60});
    EXPECT_EQ(run.exit_code, 0) << run.err;
    const PixelmatchResult result = parsePixelmatchOutput(run.out);
    EXPECT_EQ(result.counts.size(), 2 * kThresholds.size()) << run.out;
    return result;
  }
  test::ScratchDir dir_;
};

TEST_F(PixelmatchCrossCheck, TheYiqCountEqualsPixelmatchsOnProjectPairs) {
  SKIP_WITHOUT_PIXELMATCH();
  int nonzero = 0, aa_differs = 0;
  for (const Pair& pair : projectPairs()) {
    SCOPED_TRACE(pair.name);
    const fs::path a = dir_.path() / "expected.png", b = dir_.path() / "actual.png";
    const PixelmatchResult result = pixelmatchCounts(pair, a, b);
    EXPECT_THAT(result.version, ::testing::StartsWith("7.2."));
    // The images as dqanim reads them back, as pixelmatch did.
    const Image expected = *readPng(a), actual = *readPng(b);
    for (const PixelmatchCount& theirs : result.counts) {
      const YiqCount ours = countYiqDifferences(expected, actual, parseThreshold(theirs.threshold),
                                                !theirs.include_aa);
      EXPECT_EQ(ours.differing, theirs.count)
          << "threshold " << theirs.threshold
          << (theirs.include_aa ? ", includeAA" : ", AA skipped");
      if (ours.differing > 0) ++nonzero;
      if (!theirs.include_aa && ours.aa_skipped > 0) ++aa_differs;
    }
  }
  // The pairs exercise both branches: pixels counted, and pixels skipped as anti-aliasing.
  EXPECT_GT(nonzero, 50);
  EXPECT_GT(aa_differs, 10);
}

TEST_F(PixelmatchCrossCheck, TheCliReportsPixelmatchsCount) {
  SKIP_WITHOUT_PIXELMATCH();
  const std::vector<Pair> pairs = projectPairs();
  for (const Pair& pair : {pairs[0], pairs[2], pairs[3]}) {
    SCOPED_TRACE(pair.name);
    const fs::path a = dir_.path() / "expected.png", b = dir_.path() / "actual.png";
    for (const PixelmatchCount& theirs : pixelmatchCounts(pair, a, b).counts) {
      std::vector<std::string> args = {"diff", a.string(),    b.string(),       "--metric",
                                       "yiq",  "--threshold", theirs.threshold, "--json"};
      if (!theirs.include_aa) args.push_back("--ignore-aa");
      const test::CliRun run = test::runCli(args);
      EXPECT_EQ(run.exit_code, theirs.count > 0 ? 1 : 0) << run.err;
      // The image's count in the JSON (the one "pixels_over_threshold" key of a file comparison).
      std::smatch match;
      ASSERT_TRUE(
          std::regex_search(run.out, match, std::regex("\"pixels_over_threshold\": ([0-9]+)")))
          << run.out;
      EXPECT_EQ(match[1].str(), std::to_string(theirs.count)) << "threshold " << theirs.threshold;
    }
  }
}

}  // namespace
}  // namespace dqanim::image
