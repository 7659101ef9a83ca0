#include "scene/scene_keys.h"

#include "crackfx/key.h"
#include "crackfx/profile.h"
#include "scene/scene_build.h"

namespace crackfx::scene {
namespace {

// Input image `index` hashed, or its hash as the caller found it.
std::uint64_t imageHash(const EffectInputs& in, InputHashes::Index index, const Image* image,
                        int threads) {
  return in.hashes != nullptr ? in.hashes->image[index] : hashInput(image, threads);
}

bool anyCentral(const EffectParams& p) {
  return p.sites[kFrontLayer].distribution == SiteDistribution::Central ||
         p.sites[kBackLayer].distribution == SiteDistribution::Central;
}

}  // namespace

MatteParams matteParamsOf(const EffectParams& p) {
  MatteParams m;
  m.outline = p.outline;
  m.pinholeArea = p.contours.minArea;
  m.pinholeThreshold = float(p.contours.threshold);
  return m;
}

std::uint64_t mattesKeyOf(const EffectInputs& in, const MatteParams& mattes, int threads) {
  KeyBuilder k(0x6d6174746573);
  const InkOutlineParams& outline = mattes.outline;
  k.add(mattes.pinholeArea).add(mattes.pinholeThreshold);
  // The outline band is found in the plate: with it, the mattes depend on the Source too.
  if (outline.mode != OutlineMode::Off) {
    k.add(int(outline.mode)).add(outline.width);
    k.add(imageHash(in, InputHashes::kSource, in.source, threads));
  }
  k.add(imageHash(in, InputHashes::kFrontMatte, in.frontMatte, threads));
  k.add(imageHash(in, InputHashes::kBackMatte, in.backMatte, threads));
  k.add(imageHash(in, InputHashes::kShadowMatte, in.shadowMatte, threads)).add(in.renderScale);
  if (in.source != nullptr) k.add(in.source->width).add(in.source->height).add(in.source->channels);
  if (in.frameWidth > 0 || in.frameHeight > 0) k.add(in.frameWidth).add(in.frameHeight);
  return k.value();
}

std::uint64_t sceneKeyOf(std::uint64_t mattesKey, const EffectParams& p) {
  KeyBuilder k(0x7363656e65);
  k.add(mattesKey).add(p.contours).add(p.sites);
  if (anyCentral(p)) k.add(impactPositions(p));
  return k.value();
}

std::uint64_t texturesKeyOf(const Scene& scene, const EffectInputs& inputs, int threads) {
  const profile::Scope timer("hash texture inputs");
  KeyBuilder k(0x7465787475726573);
  k.add(scene.mattesKey).add(imageHash(inputs, InputHashes::kSource, inputs.source, threads));
  k.add(imageHash(inputs, InputHashes::kBackTexture, inputs.backTexture, threads));
  k.add(imageHash(inputs, InputHashes::kBackground, inputs.background, threads));
  return k.value();
}

}  // namespace crackfx::scene
