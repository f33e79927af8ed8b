// Images read back from the two renderers, the comparison rule and
// the PNG files written when it fails.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace imgui_client {

// 8-bit RGB, rows top to bottom.
struct Image {
    int width = 0;
    int height = 0;
    std::vector<uint8_t> rgb;
};

// A pixel differs when a channel is more than this apart (8/255).
constexpr int kChannelTolerance = 8;
// At least this fraction of pixels must not differ...
constexpr double kMinMatchingFraction = 0.995;
// ...and no connected region of differing pixels may be larger than this
// (in width or height): text and clip edges must match.
constexpr int kMaxRegionSize = 4;

struct Comparison {
    bool sameSize = false;
    long differing = 0;           // pixels more than kChannelTolerance apart
    double matchingFraction = 0;  // pixels that do not differ / all pixels
    int largestRegionWidth = 0;   // the largest 8-connected region of differing
    int largestRegionHeight = 0;  // pixels (its bounding box)
    int largestRegionX = 0, largestRegionY = 0;
    int maxChannelDifference = 0;
    bool passes() const;
};

Comparison CompareImages(const Image& actual, const Image& reference);

// White where the images differ by more than the tolerance, the reference
// darkened elsewhere.
Image DifferenceImage(const Image& actual, const Image& reference);

bool WritePng(const Image& image, const std::string& path);

}  // namespace imgui_client
