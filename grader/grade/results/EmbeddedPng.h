// Images carried inside a results file: PNG as a data: URL, shrunk where space is short.
#pragma once

#include <string>
#include <vector>

#include "ImageDiff.h"

// Base64 (RFC 4648: A-Z a-z 0-9 + /, padded with '=').
std::string base64(const std::vector<unsigned char> &bytes);

// The image shrunk by factor (>= 1) in each direction: each pixel is the mean of the
// (up to) factor x factor pixels it covers; the size is rounded up.
RgbImage shrunk(const RgbImage &image, int factor);

// "data:image/png;base64,..." of the image shrunk by factor; "" when it cannot be encoded.
std::string pngDataUrl(const RgbImage &image, int factor);
