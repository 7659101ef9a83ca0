// buildCamera: single-view metrology from the handles. The pitch puts the horizon at its row;
// the floor row (where the object stands) and the object's top row, seen at known angles below
// and above the horizon, fix the camera height h from the object's real height H:
//   H = h + D tan(beta),  D = h / tan(alpha)  =>  h = H tan(alpha) / (tan(alpha) + tan(beta)),
// alpha = depression of the floor row, beta = elevation of the top row, D = distance of the
// vertical plane where the object stands. An object that hangs (its bottom row, at elevation
// gamma, on or above the horizon) is H tall itself over a floor line below it:
//   H = D (tan(beta) - tan(gamma))  =>  h = H tan(alpha) / (tan(beta) - tan(gamma)).
#include <cmath>
#include <string>

#include "common/number_text.h"
#include "crackfx/camera.h"

namespace crackfx {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Where the pieces of an object that hangs fall to: this share of the way from the frame's
// bottom up to the horizon (the floor under a banner, a hanging lamp, a bird).
constexpr double kHangingFloorShare = 0.25;

// The camera's orientation: pitched down by atan((horizon - centre) / focal) about x.
void setOrientation(Camera& c, double horizonY) {
  const double pitch = std::atan((horizonY - 0.5 * c.frameHeight) / c.focal);
  c.right = {1, 0, 0};
  c.forward = {0, -std::sin(pitch), -std::cos(pitch)};
  c.up = {0, std::cos(pitch), -std::sin(pitch)};
}

// Unnormalised direction of the centre-column ray of image row y.
Vec3 rowDirection(const Camera& c, double y) {
  return c.forward * c.focal + c.up * (y - 0.5 * c.frameHeight);
}

}  // namespace

CameraParams defaultCameraParams() {
  return CameraParams{};
}

Status validate(const CameraParams& p) {
  if (!std::isfinite(p.horizonY)) {
    return Status::error("Horizon is not a number: set the horizon handle to an image row");
  }
  if (!p.floorFromMattes && !std::isfinite(p.floorY)) {
    return Status::error("Floor Line is not a number: set the floor handle to an image row");
  }
  if (!(p.fovDegrees > 1.0 && p.fovDegrees < 170.0)) {
    return Status::error("Field of View is " + numberText(p.fovDegrees) +
                         " degrees: set it between 1 and 170 degrees");
  }
  if (!(p.objectHeight > 0.0 && std::isfinite(p.objectHeight))) {
    return Status::error("Object Height is " + numberText(p.objectHeight) +
                         " metres: set the object's real height, a positive number of metres");
  }
  return Status::success();
}

Status buildCamera(const CameraParams& params, int frameWidth, int frameHeight,
                   const Box2& objectBounds, Camera& camera) {
  if (Status s = validate(params); !s) return s;
  if (frameWidth <= 0 || frameHeight <= 0) {
    return Status::error("the frame is empty (" + numberText(frameWidth) + " x " +
                         numberText(frameHeight) + " pixels): connect a Source image");
  }
  const bool finiteBounds = std::isfinite(objectBounds.min.y) && std::isfinite(objectBounds.max.y);
  if (objectBounds.empty() || !finiteBounds || !(objectBounds.max.y > objectBounds.min.y)) {
    return Status::error("the mattes have no height: paint the object into the Front Matte");
  }
  const double bottomY = objectBounds.min.y, topY = objectBounds.max.y;
  const bool hangs = params.floorFromMattes && !(bottomY < params.horizonY);
  if (hangs && !(params.horizonY > 0)) {
    return Status::error("the object hangs above the Horizon (row " + numberText(params.horizonY) +
                         "), which leaves no ground in the frame for its pieces to fall to: "
                         "move the horizon handle up into the frame");
  }
  const double floorY = !params.floorFromMattes ? params.floorY
                        : hangs                 ? kHangingFloorShare * params.horizonY
                                                : bottomY;
  if (!(floorY < params.horizonY)) {
    return Status::error("the Floor Line (row " + numberText(floorY) +
                         ") is on or above the Horizon (row " + numberText(params.horizonY) +
                         "): move the horizon handle above the floor line, or the floor line down");
  }
  if (!(topY > floorY)) {
    return Status::error("the Floor Line (row " + numberText(floorY) +
                         ") is above the object's top (row " + numberText(topY) +
                         "): move the floor line down to where the object stands");
  }

  Camera c;
  c.frameWidth = frameWidth;
  c.frameHeight = frameHeight;
  c.focal = 0.5 * frameWidth / std::tan(0.5 * params.fovDegrees * kPi / 180.0);
  setOrientation(c, params.horizonY);

  const Vec3 dFloor = rowDirection(c, floorY);
  const Vec3 dTop = rowDirection(c, topY);
  if (!(dFloor.z < 0 && dTop.z < 0)) {
    return Status::error(
        "the camera would look straight down or up: move the Horizon closer to the object, or "
        "lower the Field of View");
  }
  const double tanDepression = dFloor.y / dFloor.z;  // > 0: the floor row is below the horizon
  const double tanElevation = dTop.y / -dTop.z;      // < 0 when the top is below the horizon
  const Vec3 dBottom = rowDirection(c, bottomY);
  const double span = hangs ? tanElevation - dBottom.y / -dBottom.z : tanDepression + tanElevation;
  const double height = params.objectHeight * tanDepression / span;
  const double floorDepth = height / tanDepression;
  if (!(std::isfinite(height) && height > 0 && std::isfinite(floorDepth))) {
    return Status::error(
        "the Horizon is too close to the Floor Line for the camera to be solved: "
        "move the horizon handle further above the floor line");
  }

  c.position = {0, height, 0};
  c.metresPerPixelAtObject = floorDepth / -dFloor.z;
  c.horizonY = params.horizonY;
  c.floorY = floorY;
  c.floorDepth = floorDepth;
  c.objectHeight = params.objectHeight;
  c.objectBounds = objectBounds;
  c.hangs = hangs;
  camera = c;
  return Status::success();
}

}  // namespace crackfx
