// Proxy renders: the host's filter that makes input images smaller for a render scale below 1.
#pragma once

#include <string>

#include "crackfx/image.h"
#include "crackfx/status.h"

namespace crackfx::job {

// `full` (1 or 4 channels) at render scale `scale` as a `width` x `height` image (a
// host::ImageResizer for Instance::setRenderScale): OpenImageIO's resize with a box filter one
// output pixel wide, so each output pixel is the mean of the input area it covers, which keeps
// premultiplied colour and mattes' coverage (no ringing, nothing made outside the inputs'
// range). Where width / scale is not the input's width (a scale that does not divide it), the
// last column reaches past the image, where its edge pixels are repeated; the footprint is
// rounded up to whole input pixels, off from 1 / scale by less than one input pixel across the
// image. Deterministic.
Status resizeForProxy(const Image& full, double scale, int width, int height, Image* out);

// Parses --render-scale's text: a number with 0 < scale <= 1.
Status parseRenderScale(const std::string& text, double* scale);

}  // namespace crackfx::job
