#include "job/clip_files.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>

#include "io/exr_header_check.h"
#include "io/image_read.h"
#include "job/output_pattern.h"

namespace crackfx::job {
namespace {

io::ReadRequest requestFor(const ClipFile& file, const std::string& path) {
  io::ReadRequest request;
  request.path = path;
  request.what = "clip " + file.clip;
  request.colourSpace = file.colourSpace;
  request.matte = file.matte;
  request.alphaOnly = file.alphaOnly;
  return request;
}

std::string parText(double par) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", par);
  return text;
}

// Frames of a sequence, read on first use and kept (a render asks for a few frames many times).
class SequenceSource : public host::ClipSource {
 public:
  SequenceSource(const io::ColourConfig& colour, ClipFile file, OutputPattern pattern, int width,
                 int height, double pixelAspectRatio)
      : colour_(colour),
        file_(std::move(file)),
        pattern_(std::move(pattern)),
        width_(width),
        height_(height),
        pixelAspectRatio_(pixelAspectRatio) {}

  Status frame(double time, std::shared_ptr<const Image>* image) override {
    int number = int(std::lround(time));
    std::lock_guard<std::mutex> lock(mutex_);
    auto found = frames_.find(number);
    if (found != frames_.end()) {
      *image = found->second;
      return Status::success();
    }
    io::ReadResult result;
    Status status = io::readImage(colour_, requestFor(file_, pattern_.pathFor(number)), &result);
    if (!status.ok()) return status;
    if (result.image.width != width_ || result.image.height != height_) {
      return Status::error(
          "clip " + file_.clip + " frame " + std::to_string(number) + " ('" +
          pattern_.pathFor(number) + "') is " + std::to_string(result.image.width) + "x" +
          std::to_string(result.image.height) + " but the sequence is " + std::to_string(width_) +
          "x" + std::to_string(height_) + "; give frames of one size");
    }
    if (result.pixelAspectRatio != pixelAspectRatio_) {
      return Status::error("clip " + file_.clip + " frame " + std::to_string(number) + " ('" +
                           pattern_.pathFor(number) + "') has pixel aspect ratio " +
                           parText(result.pixelAspectRatio) + " but the sequence has " +
                           parText(pixelAspectRatio_) + "; give frames of one pixel aspect ratio");
    }
    // Keep a bounded number of frames: enough for temporal effects, not the whole shot.
    if (frames_.size() >= 8) frames_.erase(frames_.begin());
    auto shared = std::make_shared<const Image>(std::move(result.image));
    frames_[number] = shared;
    *image = shared;
    return Status::success();
  }
  std::string identity(double time) const override {
    return pattern_.pathFor(int(std::lround(time)));
  }
  int width() const override { return width_; }
  int height() const override { return height_; }
  double pixelAspectRatio() const override { return pixelAspectRatio_; }
  int channels() const override { return file_.alphaOnly ? 1 : 4; }

  void seed(int number, std::shared_ptr<const Image> image) { frames_[number] = std::move(image); }

 private:
  const io::ColourConfig& colour_;
  ClipFile file_;
  OutputPattern pattern_;
  int width_, height_;
  double pixelAspectRatio_;
  std::mutex mutex_;
  std::map<int, std::shared_ptr<const Image>> frames_;
};

// The size and pixel aspect ratio every frame of a clip has.
struct FrameShape {
  int width = 0, height = 0;
  double pixelAspectRatio = 1.0;
};

// A read whose image is not `shape`: the file changed since the clip was opened.
Status checkShape(const ClipFile& file, const std::string& path, const Image& image,
                  const FrameShape& shape) {
  if (image.width == shape.width && image.height == shape.height) return Status::success();
  return Status::error("clip " + file.clip + " ('" + path + "') is " + std::to_string(image.width) +
                       "x" + std::to_string(image.height) + " but its header said " +
                       std::to_string(shape.width) + "x" + std::to_string(shape.height) +
                       " when it was opened; do not change a clip's file during a render");
}

// A still EXR whose pixels are read when the plug-in first fetches them: a frame refused by
// its size (the plug-in checks it before fetching) never costs the read.
class ExrStillSource : public host::ClipSource {
 public:
  ExrStillSource(const io::ColourConfig& colour, ClipFile file, FrameShape shape)
      : colour_(colour), file_(std::move(file)), shape_(shape) {}

  Status frame(double, std::shared_ptr<const Image>* image) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!image_) {
      io::ReadResult result;
      Status status = io::readImage(colour_, requestFor(file_, file_.path), &result);
      if (!status.ok()) return status;
      if (Status s = checkShape(file_, file_.path, result.image, shape_); !s) return s;
      image_ = std::make_shared<const Image>(std::move(result.image));
    }
    *image = image_;
    return Status::success();
  }
  std::string identity(double) const override { return file_.path; }
  int width() const override { return shape_.width; }
  int height() const override { return shape_.height; }
  double pixelAspectRatio() const override { return shape_.pixelAspectRatio; }
  int channels() const override { return file_.alphaOnly ? 1 : 4; }

 private:
  const io::ColourConfig& colour_;
  ClipFile file_;
  FrameShape shape_;
  std::mutex mutex_;
  std::shared_ptr<const Image> image_;
};

// An EXR's frame shape from its header alone, when the header is sound and says a pixel aspect
// ratio the reader takes (else the file is read now, to fail with the reader's own message).
bool exrShape(const ClipFile& file, const std::string& path, FrameShape* shape) {
  if (!io::checkExrHeaders(path, "clip " + file.clip + " image '" + path + "'").ok()) return false;
  if (!io::readExrFrameShape(path, &shape->width, &shape->height, &shape->pixelAspectRatio)) {
    return false;
  }
  const double par = shape->pixelAspectRatio;
  return std::isfinite(par) && par >= 0.01 && par <= 100.0;
}

}  // namespace

Status openClipFile(const io::ColourConfig& colour, const ClipFile& file, int firstFrame,
                    std::shared_ptr<host::ClipSource>* source) {
  OutputPattern pattern;
  Status status = parseFramePattern(file.path, &pattern);
  if (!status.ok()) return Status::error("clip " + file.clip + ": " + status.message());
  std::string path = pattern.hasFrame ? pattern.pathFor(firstFrame) : file.path;
  FrameShape shape;
  if (exrShape(file, path, &shape)) {
    if (!pattern.hasFrame) {
      *source = std::make_shared<ExrStillSource>(colour, file, shape);
    } else {
      *source = std::make_shared<SequenceSource>(colour, file, pattern, shape.width, shape.height,
                                                 shape.pixelAspectRatio);
    }
    return Status::success();
  }
  io::ReadResult result;
  status = io::readImage(colour, requestFor(file, path), &result);
  if (!status.ok()) return status;
  auto image = std::make_shared<const Image>(std::move(result.image));
  if (!pattern.hasFrame) {
    *source = std::make_shared<host::StillSource>(image, file.path, result.pixelAspectRatio);
    return Status::success();
  }
  auto sequence = std::make_shared<SequenceSource>(colour, file, pattern, image->width,
                                                   image->height, result.pixelAspectRatio);
  sequence->seed(firstFrame, image);
  *source = sequence;
  return Status::success();
}

}  // namespace crackfx::job
