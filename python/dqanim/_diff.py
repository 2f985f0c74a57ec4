"""dqanim.diff: the comparison of `dqanim diff --json`, as a dict."""

import json
import os

from . import _core


def diff(expected, actual, metric="delta", *, max_delta=None, mean_delta=None, max_pixels=None,
         threshold=None, min_ssim=None, ignore_aa=False, diff=None):
    """Compares rendered images with expected (golden) ones: the dict `dqanim diff --json` prints.

    expected, actual: two PNG files, two directories of them (matched by file name), or two images
        in memory (arrays of shape (H, W, 3|4) uint8, e.g. Scene.render's).
    metric: "delta" (the largest channel difference, 0–255), "yiq" (pixelmatch's perceptual
        distance; threshold 0–1) or "ssim" (also the mean SSIM of the luma, bounded by min_ssim).
    max_delta, mean_delta, max_pixels (a count or "0.1%"), threshold, min_ssim, ignore_aa: the
        bounds of `dqanim diff` (docs/diff.md); with none the comparison is exact.
    diff: where to write a diff image (a folder of them for directories) when images differ.

    Keys: result ("pass" or "different"), exit_code (0 or 1, as the command's), expected, actual,
    mode, options, images (per image: max_delta, mean_delta, pixels_over_threshold, psnr, …),
    missing, extra, failures, report (None). Raises dqanim.Error for unusable input.
    """
    bounds = _core._Bounds()
    bounds.metric = metric
    bounds.max_delta = max_delta
    bounds.mean_delta = mean_delta
    bounds.max_pixels = "" if max_pixels is None else str(max_pixels)
    bounds.threshold = threshold
    bounds.min_ssim = min_ssim
    bounds.ignore_aa = bool(ignore_aa)
    return json.loads(_core._diff_json(expected, actual, bounds,
                                       None if diff is None else os.fspath(diff)))
