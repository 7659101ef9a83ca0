#include "param_table.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "crackfx/key.h"
#include "crackfx/layers.h"

namespace crackfx::ofx {

namespace {

// ---- Groups ------------------------------------------------------------------------------

constexpr const char* kGroupContours = "outlineGroup";
constexpr const char* kGroupFrontSites = "frontPiecesGroup";
constexpr const char* kGroupBackSites = "backPiecesGroup";
constexpr const char* kGroupImpacts = "impactsGroup";
constexpr const char* kGroupTiming = "crackGrowthGroup";
constexpr const char* kGroupStyle = "crackLookGroup";
constexpr const char* kGroupCamera = "cameraGroup";
constexpr const char* kGroupFragments = "thicknessGroup";
constexpr const char* kGroupRelease = "releaseGroup";
constexpr const char* kGroupSimulation = "physicsGroup";
constexpr const char* kGroupLight = "lightGroup";
constexpr const char* kGroupPieceLook = "pieceLookGroup";
constexpr const char* kGroupRendering = "renderingGroup";
constexpr const char* kGroupOutput = "outputGroup";

// The values of the renderer's sample-count settings (crackfx/render.h).
constexpr int kEdgeSampleValues[] = {0, 4, 8, 16};
constexpr int kShadowSampleValues[] = {1, 4, 8};

// ---- Entry builders ----------------------------------------------------------------------

constexpr int kIntMax = std::numeric_limits<int>::max();

ParamDef entry(const char* name, const char* label, const char* hint, ParamKind kind,
               const char* group, BindFn bind) {
  ParamDef d;
  d.name = name;
  d.label = label;
  d.hint = hint;
  d.kind = kind;
  d.group = group;
  d.bind = bind;
  d.animates = false;
  return d;
}

ParamDef real(const char* name, const char* label, const char* hint, const char* group,
              ParamRange range, BindFn bind) {
  ParamDef d = entry(name, label, hint, ParamKind::Real, group, bind);
  d.range = range;
  return d;
}

ParamDef integer(const char* name, const char* label, const char* hint, const char* group,
                 ParamRange range, BindFn bind) {
  ParamDef d = entry(name, label, hint, ParamKind::Integer, group, bind);
  d.range = range;
  return d;
}

ParamDef seed(const char* name, const char* label, const char* hint, const char* group,
              BindFn bind) {
  ParamDef d = entry(name, label, hint, ParamKind::Seed, group, bind);
  d.range = {0, double(kIntMax), 0, 1000};
  return d;
}

ParamDef flag(const char* name, const char* label, const char* hint, const char* group,
              BindFn bind) {
  return entry(name, label, hint, ParamKind::Flag, group, bind);
}

ParamDef choice(const char* name, const char* label, const char* hint, const char* group,
                std::vector<const char*> options, BindFn bind) {
  ParamDef d = entry(name, label, hint, ParamKind::Choice, group, bind);
  d.options = std::move(options);
  return d;
}

ParamDef point(const char* name, const char* label, const char* hint, const char* group,
               BindFn bind) {
  ParamDef d = entry(name, label, hint, ParamKind::Point, group, bind);
  d.digits = 1;
  return d;
}

ParamDef pointY(const char* name, const char* label, const char* hint, const char* group,
                BindFn bind) {
  ParamDef d = point(name, label, hint, group, bind);
  d.kind = ParamKind::PointY;
  return d;
}

ParamDef colour(const char* name, const char* label, const char* hint, const char* group,
                BindFn bind) {
  ParamDef d = entry(name, label, hint, ParamKind::Colour, group, bind);
  d.range = {0, 1e6, 0, 1};
  return d;
}

ParamDef folder(const char* name, const char* label, const char* hint, const char* group,
                BindFn bind) {
  return entry(name, label, hint, ParamKind::Folder, group, bind);
}

// Modifiers.
ParamDef animated(ParamDef d) {
  d.animates = true;
  return d;
}
ParamDef spot(ParamDef d, Vec2 normalised) {
  d.normalisedSpot = normalised;
  return d;
}
ParamDef digits(ParamDef d, int n) {
  d.digits = n;
  return d;
}
// A length (or a speed) in pixels at 1080 lines, an area in square pixels at 1080 lines.
ParamDef length(ParamDef d) {
  d.unit = ParamUnit::Length;
  return d;
}
ParamDef area(ParamDef d) {
  d.unit = ParamUnit::Area;
  return d;
}

// Impact slot i, present whatever the length of core's list.
ImpactPoint& impact(EffectParams& p, int i) {
  if (p.impacts.size() < std::size_t(kMaxImpacts)) p.impacts.resize(kMaxImpacts);
  return p.impacts[std::size_t(i)];
}

// ---- Shared wording ----------------------------------------------------------------------

constexpr const char* kHintSiteCount =
    "How many pieces this half of the object breaks into (all its islands together). More "
    "pieces: finer cracks and smaller fragments.";
constexpr const char* kHintDistribution =
    "Even: pieces of similar size everywhere. Central: small pieces near the impact points, "
    "larger ones further away.";
constexpr const char* kHintFalloff =
    "Central distribution only: distance from the impacts, in pixels at 1080 lines, at which "
    "pieces get twice as sparse.";
constexpr const char* kHintSiteSeed =
    "Change to get a different, equally plausible crack pattern with the same settings.";
constexpr const char* kHintImpactEnable =
    "Use this impact point: cracks start from the crack-line corner nearest to it.";
constexpr const char* kHintImpactPosition =
    "Where the object is hit (drag the point in the viewer). Snapped to the nearest crack "
    "vertex; a point outside the object gives a warning.";
constexpr const char* kHintImpactStart =
    "When this impact happens, in seconds of effect time (0 is the Start Frame).";
// Units of core's release and rest parameters (crackfx/simulation.h).
constexpr const char* kHintBurst =
    "How hard pieces fly outward from the impacts when they let go. 1 is the speed of a fall "
    "from half the object's height, so the same value looks alike for a cup and a house.";
constexpr const char* kHintSpin =
    "How fast pieces start to tumble when they let go, relative to the object's size (1: "
    "about a turn per fall through the object's height).";
constexpr const char* kHintRestSpeed =
    "Pieces moving less than this, in object heights per second (and spinning slower than Rest "
    "Spin), come to rest and stay perfectly still.";
constexpr const char* kHintSides =
    "The sides and backs of this half's pieces. Auto: the Side Texture input when it is "
    "connected, else a darker tone of each piece's own colour. Colour: the Side Colour below "
    "for every piece (e.g. the terracotta inside of a vase). Texture: the Side Texture input "
    "(it must be connected), each point of a side or back coloured where it lay on the plate "
    "before the piece moved, over the darker tone where the texture is transparent. Light "
    "bands and the piece outline shade them all.";
constexpr const char* kHintSideColour =
    "With Sides set to Colour: the colour of the sides and backs of this half's pieces, "
    "scene-linear RGB, as lit by the brightest light band.";
constexpr const char* kHintSimSeed = "Change to vary the random spin and burst of the pieces.";

// ---- The table ---------------------------------------------------------------------------

std::vector<ParamDef> buildTable() {
  using Choices = std::vector<const char*>;
  return {
      // Outline: how the mattes become polygons.
      real("outlineThreshold", "Matte Threshold",
           "Matte level, from 0 to 1, where the object's outline is traced. Lower takes in more "
           "of a soft edge.",
           kGroupContours, {0.001, 0.999, 0.05, 0.95}, CRACKFX_FIELD(p.contours.threshold)),
      // A precision of the tracing, not a look: in pixels of the plate itself.
      real("outlineSimplify", "Outline Simplify",
           "Largest distance, in pixels of the plate, the simplified outline may stray from the "
           "matte edge. Higher gives straighter edges and faster renders.",
           kGroupContours, {0, 20, 0, 5}, CRACKFX_FIELD(p.contours.simplifyTolerance)),
      area(real("outlineMinArea", "Minimum Island Area",
                "Islands and holes of the matte smaller than this area, in square pixels at 1080 "
                "lines, are ignored (specks, dust); such a hole (a keyer's pinhole) is filled, so "
                "the pieces show nothing through it.",
                kGroupContours, {0, 1e8, 0, 1000}, CRACKFX_FIELD(p.contours.minArea))),

      choice("inkOutline", "Ink Outline",
             "The ink line drawn around the object belongs to it: the pieces carry it and the "
             "hole they leave includes it. Auto: the ink just outside the mattes (darker than "
             "both the background beyond and the object inside, lighter than both, or the "
             "colour of a line of another colour along the mattes' edge, and the strip of the "
             "object's fill between the line and a matte traced within it), up "
             "to Ink Outline Width; an object drawn with no line but a soft (airbrushed) edge, "
             "the part of that edge outside the mattes. "
             "Fixed Width: every pixel within that width of the mattes. Off: the mattes as "
             "given. View Mattes shows it.",
             kGroupContours, Choices{"Auto", "Off", "Fixed Width"}, CRACKFX_FIELD(p.outline.mode)),
      length(real(
          "inkOutlineWidth", "Ink Outline Width",
          "Auto: how far beyond the mattes the ink may reach; Fixed Width: the width taken. In "
          "pixels at 1080 lines (on a 540-line plate, 10 is 5 pixels), so any resolution "
          "gives the same band.",
          kGroupContours, {0, 200, 0, 30}, CRACKFX_FIELD(p.outline.width))),

      // Pieces of the front half (FH) and the back half (BH).
      integer("frontCellCount", "Front Cell Count", kHintSiteCount, kGroupFrontSites,
              {1, double(kMaxSitesPerLayer), 2, 300}, CRACKFX_FIELD(p.sites[kFrontLayer].count)),
      choice("frontDistribution", "Front Distribution", kHintDistribution, kGroupFrontSites,
             Choices{"Even", "Central"}, CRACKFX_FIELD(p.sites[kFrontLayer].distribution)),
      length(real("frontFalloff", "Front Central Falloff", kHintFalloff, kGroupFrontSites,
                  {0.001, 1e6, 10, 1000}, CRACKFX_FIELD(p.sites[kFrontLayer].falloff))),
      seed("frontSeed", "Front Seed", kHintSiteSeed, kGroupFrontSites,
           CRACKFX_FIELD(p.sites[kFrontLayer].seed)),
      integer("backCellCount", "Back Cell Count", kHintSiteCount, kGroupBackSites,
              {1, double(kMaxSitesPerLayer), 2, 300}, CRACKFX_FIELD(p.sites[kBackLayer].count)),
      choice("backDistribution", "Back Distribution", kHintDistribution, kGroupBackSites,
             Choices{"Even", "Central"}, CRACKFX_FIELD(p.sites[kBackLayer].distribution)),
      length(real("backFalloff", "Back Central Falloff", kHintFalloff, kGroupBackSites,
                  {0.001, 1e6, 10, 1000}, CRACKFX_FIELD(p.sites[kBackLayer].falloff))),
      seed("backSeed", "Back Seed", kHintSiteSeed, kGroupBackSites,
           CRACKFX_FIELD(p.sites[kBackLayer].seed)),

      // Impact points.
      flag("impact1", "Impact 1", kHintImpactEnable, kGroupImpacts,
           CRACKFX_FIELD(impact(p, 0).enabled)),
      point("impact1Position", "Impact 1 Position", kHintImpactPosition, kGroupImpacts,
            CRACKFX_FIELD(impact(p, 0).position)),
      real("impact1Start", "Impact 1 Start", kHintImpactStart, kGroupImpacts, {-3600, 3600, 0, 10},
           CRACKFX_FIELD(impact(p, 0).startTime)),
      flag("impact2", "Impact 2", kHintImpactEnable, kGroupImpacts,
           CRACKFX_FIELD(impact(p, 1).enabled)),
      spot(point("impact2Position", "Impact 2 Position", kHintImpactPosition, kGroupImpacts,
                 CRACKFX_FIELD(impact(p, 1).position)),
           {0.3, 0.45}),
      real("impact2Start", "Impact 2 Start", kHintImpactStart, kGroupImpacts, {-3600, 3600, 0, 10},
           CRACKFX_FIELD(impact(p, 1).startTime)),
      flag("impact3", "Impact 3", kHintImpactEnable, kGroupImpacts,
           CRACKFX_FIELD(impact(p, 2).enabled)),
      spot(point("impact3Position", "Impact 3 Position", kHintImpactPosition, kGroupImpacts,
                 CRACKFX_FIELD(impact(p, 2).position)),
           {0.7, 0.45}),
      real("impact3Start", "Impact 3 Start", kHintImpactStart, kGroupImpacts, {-3600, 3600, 0, 10},
           CRACKFX_FIELD(impact(p, 2).startTime)),
      flag("impact4", "Impact 4", kHintImpactEnable, kGroupImpacts,
           CRACKFX_FIELD(impact(p, 3).enabled)),
      spot(point("impact4Position", "Impact 4 Position", kHintImpactPosition, kGroupImpacts,
                 CRACKFX_FIELD(impact(p, 3).position)),
           {0.5, 0.3}),
      real("impact4Start", "Impact 4 Start", kHintImpactStart, kGroupImpacts, {-3600, 3600, 0, 10},
           CRACKFX_FIELD(impact(p, 3).startTime)),

      // Crack growth (paper §5): L = L0 + dL * t along the crack lines.
      length(real("crackInitialLength", "Initial Length",
                  "Length, in pixels at 1080 lines, of the crack burst at the moment of impact.",
                  kGroupTiming, {0, 1e6, 0, 100}, CRACKFX_FIELD(p.timing.initialLength))),
      length(real("crackSpeed", "Speed",
                  "How fast cracks run along the crack lines, in pixels at 1080 lines per "
                  "second. 0: Auto, each half cracks through in Crack Time.",
                  kGroupTiming, {0, 1e8, 0, 5000}, CRACKFX_FIELD(p.timing.speed))),
      real("crackTime", "Crack Time",
           "With Speed 0 (Auto): seconds the cracks take to run from the impact across each "
           "half of the object, whatever its size on the plate or where it is hit.",
           kGroupTiming, {0.001, 3600, 0.05, 2}, CRACKFX_FIELD(p.timing.crackTime)),
      choice("backStart", "Back Half Starts",
             "After Front: the back half starts cracking once the front half has cracked "
             "through. Delay: it starts a fixed time after each impact.",
             kGroupTiming, Choices{"After Front", "Delay"}, CRACKFX_FIELD(p.timing.backStart)),
      real("backDelay", "Back Half Delay",
           "Seconds between the front half (or the impact, with Delay) and the back half "
           "starting to crack.",
           kGroupTiming, {0, 3600, 0, 2}, CRACKFX_FIELD(p.timing.backDelay)),

      // Crack look (paper Figs. 5-6): W = W0 + dW * age, zigzag, ink.
      animated(
          length(real("crackWidth", "Width", "Width of a new crack line, in pixels at 1080 lines.",
                      kGroupStyle, {0, 1000, 0, 10}, CRACKFX_FIELD(p.drawing.width0)))),
      animated(length(real("crackWidening", "Widening",
                           "How fast a crack line widens as it ages, in pixels at 1080 lines "
                           "per second.",
                           kGroupStyle, {0, 1e5, 0, 20}, CRACKFX_FIELD(p.drawing.widthSpeed)))),
      animated(length(real("crackMaxWidth", "Max Width",
                           "Widest a crack line gets, in pixels at 1080 lines.", kGroupStyle,
                           {0, 1000, 0, 20}, CRACKFX_FIELD(p.drawing.widthMax)))),
      animated(length(real("zigAmplitude", "Zigzag Amount",
                           "How far, in pixels at 1080 lines, crack lines zigzag to either side "
                           "of a straight line.",
                           kGroupStyle, {0, 1000, 0, 10}, CRACKFX_FIELD(p.drawing.zigAmplitude)))),
      animated(length(real("zigWavelength", "Zigzag Spacing",
                           "Distance, in pixels at 1080 lines, between the corners of a crack "
                           "line's zigzag.",
                           kGroupStyle, {0, 1e5, 1, 50}, CRACKFX_FIELD(p.drawing.zigWavelength)))),
      animated(length(real("tipTaper", "Tip Taper",
                           "Length, in pixels at 1080 lines, over which a growing crack narrows "
                           "to a point.",
                           kGroupStyle, {0, 1e5, 0, 50}, CRACKFX_FIELD(p.drawing.tipTaper)))),
      animated(colour("inkColour", "Ink Colour", "Colour of the crack lines, scene-linear RGB.",
                      kGroupStyle, CRACKFX_FIELD(p.drawing.ink))),
      animated(real("inkOpacity", "Ink Opacity",
                    "Opacity of the crack lines, 0 (invisible) to 1 (solid ink).", kGroupStyle,
                    {0, 1, 0, 1}, CRACKFX_FIELD(p.drawing.opacity))),
      seed("crackSeed", "Zigzag Seed",
           "Change to get different zigzags along the same crack lines.", kGroupStyle,
           CRACKFX_FIELD(p.drawing.seed)),

      // Camera and ground (paper §6): handles the user sees on the image.
      flag("horizonFromPlate", "Horizon From Plate",
           "The horizon is found where a sky painted in the plate meets the ground: a level "
           "edge across the frame above the floor line, under a sky blue band reaching the "
           "frame's top. Where there is none (a wall over a floor, a grey sky), the Horizon "
           "handle is used. Untick to place the horizon yourself. View Ground shows it.",
           kGroupCamera, CRACKFX_FIELD(p.camera.horizonFromPlate)),
      pointY("horizon", "Horizon",
             "With Horizon From Plate off, or no horizon found in the plate: drag to the "
             "height of the horizon in the plate; only its height is used. Sets the camera's "
             "tilt.",
             kGroupCamera, CRACKFX_FIELD(YOnly{p.camera.horizonY})),
      flag("floorFromMattes", "Floor From Mattes",
           "The object stands on the ground at the bottom of its mattes; one whose mattes end "
           "on or above the horizon hangs (a banner, a lamp), and its pieces fall to a floor "
           "line a quarter of the way up from the frame's bottom to the horizon. Untick to "
           "place the floor line yourself.",
           kGroupCamera, CRACKFX_FIELD(p.camera.floorFromMattes)),
      pointY("floor", "Floor Line",
             "With Floor From Mattes off: drag to the height where the object touches the "
             "ground; only its height is used. Must be below the horizon.",
             kGroupCamera, CRACKFX_FIELD(YOnly{p.camera.floorY})),
      digits(real("fieldOfView", "Field of View",
                  "Horizontal field of view of the camera that shot the plate, in degrees.",
                  kGroupCamera, {2, 165, 10, 120}, CRACKFX_FIELD(p.camera.fovDegrees)),
             1),
      real("objectHeight", "Object Height",
           "Real height of the object, in metres (from the floor line to its top; of its "
           "mattes when it hangs). Sets the scale of the world: small objects fall and bounce "
           "faster on screen.",
           kGroupCamera, {1e-4, 1e5, 0.05, 5}, CRACKFX_FIELD(p.camera.objectHeight)),

      // Thickness of the fragments (paper §6, Fig. 7).
      choice("objectType", "Object Type",
             "Hollow: pieces as thick as Thickness (a shell, e.g. an egg). Solid: one and a "
             "half times as thick (e.g. a rock).",
             kGroupFragments, Choices{"Hollow", "Solid"}, CRACKFX_FIELD(p.fragments.type)),
      real("thickness", "Thickness",
           "Thickness of the pieces, as a fraction of the object's height.", kGroupFragments,
           {0.001, 1, 0.005, 0.3}, CRACKFX_FIELD(p.fragments.thickness)),
      real("backDepth", "Back Depth",
           "How far behind the front half the back half sits, as a fraction of the object's "
           "width.",
           kGroupFragments, {0, 10, 0, 2}, CRACKFX_FIELD(p.fragments.backDepth)),

      // Release of the pieces.
      choice("releaseMode", "Release",
             "Whole Object: every piece lets go once the cracks have crossed the object. Per "
             "Piece: each piece lets go once its own edges have cracked.",
             kGroupRelease, Choices{"Whole Object", "Per Piece"}, CRACKFX_FIELD(p.release.mode)),
      real("releaseDelay", "Release Delay",
           "Seconds between the cracks completing and the pieces starting to fall.", kGroupRelease,
           {0, 3600, 0, 1}, CRACKFX_FIELD(p.release.delay)),
      real("burst", "Burst", kHintBurst, kGroupRelease, {0, 10, 0, 3},
           CRACKFX_FIELD(p.release.burst)),
      real("spin", "Spin", kHintSpin, kGroupRelease, {0, 20, 0, 10}, CRACKFX_FIELD(p.release.spin)),
      seed("releaseSeed", "Release Seed", kHintSimSeed, kGroupRelease,
           CRACKFX_FIELD(p.release.seed)),

      // Physics (paper §6).
      real("gravity", "Gravity", "Downward pull, in metres per second squared (Earth: 9.81).",
           kGroupSimulation, {0, 100, 0, 20}, CRACKFX_FIELD(p.sim.gravity)),
      real("restitution", "Restitution",
           "How much pieces bounce: 0 not at all, 1 back to the height they fell from.",
           kGroupSimulation, {0, 1, 0, 1}, CRACKFX_FIELD(p.sim.restitution)),
      real("friction", "Friction",
           "How much pieces grip the ground and each other: 0 ice, 1 rubber.", kGroupSimulation,
           {0, 5, 0, 1.5}, CRACKFX_FIELD(p.sim.friction)),
      real("density", "Density",
           "Density of the material, in kilograms per cubic metre (glass 2500, wood 600).",
           kGroupSimulation, {1, 1e5, 100, 5000}, CRACKFX_FIELD(p.sim.density)),
      real("linearDamping", "Linear Damping",
           "Air drag: the fraction of their speed pieces lose per second, 0 to 0.99.",
           kGroupSimulation, {0, 0.99, 0, 0.5}, CRACKFX_FIELD(p.sim.linearDamping)),
      real("angularDamping", "Angular Damping",
           "Spin drag: the fraction of their spin pieces lose per second, 0 to 0.99.",
           kGroupSimulation, {0, 0.99, 0, 0.5}, CRACKFX_FIELD(p.sim.angularDamping)),
      choice("collisionShape", "Collision Shape",
             "Convex Hull: pieces collide with their true shape. Box: with their bounding box, "
             "faster and rougher.",
             kGroupSimulation, Choices{"Convex Hull", "Box"}, CRACKFX_FIELD(p.sim.shape)),
      real("restSpeed", "Rest Speed", kHintRestSpeed, kGroupSimulation, {1e-6, 10, 0.001, 0.2},
           CRACKFX_FIELD(p.sim.restSpeed)),
      real("restSpin", "Rest Spin",
           "Pieces spinning slower than this, in radians per second, may come to rest.",
           kGroupSimulation, {1e-6, 100, 0.01, 2}, CRACKFX_FIELD(p.sim.restSpin)),
      real("restDuration", "Rest Duration",
           "Seconds a piece must stay below Rest Speed and Rest Spin before it freezes, so "
           "piles stop shimmering.",
           kGroupSimulation, {0, 10, 0, 1}, CRACKFX_FIELD(p.sim.restDuration)),
      real("maxDuration", "Max Duration",
           "Seconds after the first release by which every piece is stopped, even if still "
           "moving (a safety net; a warning says when it was needed).",
           kGroupSimulation, {0.1, 600, 1, 60}, CRACKFX_FIELD(p.sim.maxDuration)),

      // Light and shadows (paper §7).
      flag("lightFromShadow", "Light From Painted Shadow",
           "With a Shadow Matte connected: the light's direction and the shadow darkness are "
           "taken from the painted shadow (Light Azimuth, Light Elevation and Shadow Darkness "
           "are then not used). Off, or without a Shadow Matte: the parameters below rule.",
           kGroupLight, CRACKFX_FIELD(p.shadows.lightFromPaintedShadow)),
      animated(digits(
          real("lightAzimuth", "Light Azimuth",
               "Where the light comes from, in degrees around the vertical: 0 from behind the "
               "camera, 90 from the right of the frame, -90 from the left, 180 from behind the "
               "object.",
               kGroupLight, {-180, 180, -180, 180}, CRACKFX_FIELD(p.render.light.azimuthDegrees)),
          1)),
      animated(
          digits(real("lightElevation", "Light Elevation",
                      "Height of the light above the ground, in degrees: 90 is straight "
                      "overhead, low lights cast long shadows. It must be above 0 (above "
                      "the horizon).",
                      kGroupLight, {0, 90, 5, 90}, CRACKFX_FIELD(p.render.light.elevationDegrees)),
                 1)),
      animated(real("shadowSoftness", "Shadow Softness",
                    "Angular size of the light, in degrees: 0 gives hard shadow edges, more a "
                    "wider penumbra in flat bands. At most twice the Light Elevation.",
                    kGroupLight, {0, 20, 0, 10}, CRACKFX_FIELD(p.render.light.softnessDegrees))),
      animated(real("shadowDarkness", "Shadow Darkness",
                    "Opacity of a full computed shadow, from 0 (no shadows) to 1 (black).",
                    kGroupLight, {0, 1, 0, 1}, CRACKFX_FIELD(p.render.light.shadowDarkness))),
      integer("shadowBands", "Shadow Bands",
              "Flat tones of a shadow: 1 one tone, 2 the shadow and a half tone across its "
              "penumbra, more for finer steps (up to 8).",
              kGroupLight, {1, 8, 1, 8}, CRACKFX_FIELD(p.render.light.shadowBands)),
      real("shadowFade", "Shadow Fade",
           "Seconds over which, from the first piece letting go, the painted shadow fades out "
           "(the background under it filled) and the computed shadows fade in. 0: at once.",
           kGroupLight, {0, 3600, 0, 2}, CRACKFX_FIELD(p.shadows.fadeSeconds)),

      // Look of the pieces' sides in 3D.
      integer("lightBands", "Light Bands",
              "Flat light tones on the sides and backs of the pieces: 1 no shading, 3 the usual "
              "cartoon look (up to 8).",
              kGroupPieceLook, {1, 8, 1, 8}, CRACKFX_FIELD(p.render.light.bands)),
      animated(real("bandContrast", "Band Contrast",
                    "How much darker the darkest light band is than a side's colour, from 0 "
                    "(flat) to 1 (black).",
                    kGroupPieceLook, {0, 1, 0, 1}, CRACKFX_FIELD(p.render.light.bandContrast))),
      flag("pieceOutline", "Piece Outline",
           "Ink a thin line along the edges of the pieces' sides and backs (their fronts carry "
           "the drawn cracks).",
           kGroupPieceLook, CRACKFX_FIELD(p.render.outline.enabled)),
      animated(length(real("pieceOutlineWidth", "Outline Width",
                           "Width of the pieces' outline, in pixels at 1080 lines, measured "
                           "into each face.",
                           kGroupPieceLook, {0, 50, 0, 5}, CRACKFX_FIELD(p.render.outline.width)))),
      animated(colour("pieceOutlineColour", "Outline Colour",
                      "Colour of the pieces' outline, scene-linear RGB.", kGroupPieceLook,
                      CRACKFX_FIELD(p.render.outline.colour))),
      choice("frontSides", "Front Sides", kHintSides, kGroupPieceLook,
             Choices{"Auto", "Colour", "Texture"},
             CRACKFX_FIELD(p.fragments.sides[kFrontLayer].tone)),
      colour("frontSideColour", "Front Side Colour", kHintSideColour, kGroupPieceLook,
             CRACKFX_FIELD(p.fragments.sides[kFrontLayer].colour)),
      choice("backSides", "Back Sides", kHintSides, kGroupPieceLook,
             Choices{"Auto", "Colour", "Texture"},
             CRACKFX_FIELD(p.fragments.sides[kBackLayer].tone)),
      colour("backSideColour", "Back Side Colour", kHintSideColour, kGroupPieceLook,
             CRACKFX_FIELD(p.fragments.sides[kBackLayer].colour)),

      // Rendering quality and motion blur.
      choice("edgeSamples", "Edge Samples",
             "Extra samples in pixels on an edge of a piece or a shadow band: more gives "
             "smoother edges and slower renders. 0 turns antialiasing off.",
             kGroupRendering, Choices{"0", "4", "8", "16"},
             CRACKFX_FIELD(IntChoice(p.render.edgeSamples, kEdgeSampleValues))),
      choice("shadowSamples", "Shadow Samples",
             "Rays per ground point towards the light, spread over its Shadow Softness: more "
             "gives more tones across a soft shadow's edge.",
             kGroupRendering, Choices{"1", "4", "8"},
             CRACKFX_FIELD(IntChoice(p.render.shadowSamples, kShadowSampleValues))),
      animated(digits(
          real("shutterAngle", "Shutter Angle",
               "Motion blur of the falling pieces: the share of a frame the "
               "shutter is open, in degrees (180: half a frame), centred on the "
               "frame. 0 turns motion blur off.",
               kGroupRendering, {0, 360, 0, 360}, CRACKFX_FIELD(p.motionBlur.shutterDegrees)),
          1)),
      integer("motionBlurSamples", "Motion Blur Samples",
              "Moments within the shutter the pieces are rendered at and averaged, 1 to 16: "
              "more gives smoother blur and slower renders.",
              kGroupRendering, {1, 16, 1, 16}, CRACKFX_FIELD(p.motionBlur.samples)),

      // Output.
      choice("view", "View",
             "Final: the effect. Cells: the pieces as flat colours. Crack Graph: when each "
             "crack line cracks, as colours. Mattes: the layers, their outlines and the ink "
             "outline band (yellow). Ground: the ground grid and camera handles.",
             kGroupOutput, Choices{"Final", "Cells", "Crack Graph", "Mattes", "Ground"},
             CRACKFX_FIELD(p.view)),
      choice(
          "output", "Output",
          "What the Final view outputs, in RGBA. Beauty: the effect. Fragments: the object "
          "alone over transparent. Shadow: the shadow matte in all four channels (the "
          "painted one, then the computed one). Crack Matte: the crack ink's coverage in "
          "all four channels. Fragment ID: a colour per piece in RGB, coverage in A. Depth: "
          "metres from the camera in R (infinite where nothing), the piece's id in G (-1 "
          "where none), A 1. Motion: the pieces' screen motion in pixels per frame in R and "
          "G, A 1.",
          kGroupOutput,
          Choices{"Beauty", "Fragments", "Shadow", "Crack Matte", "Fragment ID", "Depth", "Motion"},
          CRACKFX_FIELD(p.output)),
      integer("startFrame", "Start Frame",
              "The host frame at which effect time is 0 seconds; impact start times count from "
              "here.",
              kGroupOutput, {-1e7, 1e7, 0, 1000}, CRACKFX_FIELD(s.startFrame)),
      folder("cacheFolder", "Cache Folder",
             "Optional folder where the physics simulation is cached between sessions and "
             "render nodes. Empty: memory only. Cached results are identical to fresh ones.",
             kGroupOutput, CRACKFX_FIELD(s.cacheFolder)),
  };
}

// ---- Binders -----------------------------------------------------------------------------

class Reader final : public FieldBinder {
 public:
  ParamValue value;
  ParamKind kind = ParamKind::Real;

  void field(double& v) override { set(ParamKind::Real, v); }
  void field(int& v) override { set(ParamKind::Integer, v); }
  void field(std::uint64_t& v) override { set(ParamKind::Seed, double(v)); }
  void field(bool& v) override { set(ParamKind::Flag, v ? 1 : 0); }
  void field(Vec2& v) override {
    kind = ParamKind::Point;
    value.v[0] = v.x;
    value.v[1] = v.y;
  }
  void field(YOnly v) override {
    kind = ParamKind::PointY;
    value.v[1] = v.y;
  }
  void field(float (&rgb)[3]) override {
    kind = ParamKind::Colour;
    for (int i = 0; i < 3; ++i) value.v[i] = rgb[i];
  }
  void field(std::string& v) override {
    kind = ParamKind::Folder;
    value.text = v;
  }
  void field(IntChoice v) override {
    int index = 0;
    for (int i = 0; i < v.count; ++i) {
      if (v.values[i] == v.value) index = i;
    }
    set(ParamKind::Choice, index);
  }
  void choice(int& index) override { set(ParamKind::Choice, index); }

 private:
  void set(ParamKind k, double v) {
    kind = k;
    value.v[0] = v;
  }
};

class Writer final : public FieldBinder {
 public:
  Writer(const ParamDef& def, const ParamValue& value) : def_(def), value_(value) {}

  void field(double& v) override { v = value_.v[0]; }
  void field(int& v) override { v = toInt(value_.v[0]); }
  void field(std::uint64_t& v) override {
    v = value_.v[0] > 0 ? std::uint64_t(std::llround(value_.v[0])) : 0;
  }
  void field(bool& v) override { v = value_.v[0] != 0; }
  void field(Vec2& v) override { v = {value_.v[0], value_.v[1]}; }
  void field(YOnly v) override { v.y = value_.v[1]; }
  void field(float (&rgb)[3]) override {
    for (int i = 0; i < 3; ++i) rgb[i] = float(value_.v[i]);
  }
  void field(std::string& v) override { v = value_.text; }
  void field(IntChoice v) override {
    v.value = v.values[std::clamp(toInt(value_.v[0]), 0, v.count - 1)];
  }
  void choice(int& index) override {
    const int last = std::max(0, int(def_.options.size()) - 1);
    index = std::clamp(toInt(value_.v[0]), 0, last);
  }

 private:
  static int toInt(double v) {
    if (!(v == v)) return 0;  // NaN
    return int(std::clamp(std::round(v), double(std::numeric_limits<int>::min()),
                          double(std::numeric_limits<int>::max())));
  }
  const ParamDef& def_;
  const ParamValue& value_;
};

}  // namespace

Settings defaultSettings(int frameWidth, int frameHeight) {
  Settings s;
  s.effect = defaultEffectParams(frameWidth, frameHeight);
  if (s.effect.impacts.size() < std::size_t(kMaxImpacts)) s.effect.impacts.resize(kMaxImpacts);
  // Spare impact slots sit where their handles are described (hosts show them there).
  for (const ParamDef& def : paramTable()) {
    if (!def.normalisedSpot) continue;
    ParamValue spot;
    spot.v[0] = def.normalisedSpot->x * frameWidth;
    spot.v[1] = def.normalisedSpot->y * frameHeight;
    writeField(def, spot, s);
  }
  return s;
}

const std::vector<GroupDef>& paramGroups() {
  static const std::vector<GroupDef> groups = {
      {kGroupImpacts, "Impacts", true},
      {kGroupTiming, "Crack Growth", true},
      {kGroupStyle, "Crack Look", false},
      {kGroupFrontSites, "Front Half Pieces", false},
      {kGroupBackSites, "Back Half Pieces", false},
      {kGroupContours, "Outline", false},
      {kGroupCamera, "Camera And Ground", false},
      {kGroupFragments, "Thickness", false},
      {kGroupRelease, "Release", false},
      {kGroupSimulation, "Physics", false},
      {kGroupLight, "Light And Shadows", false},
      {kGroupPieceLook, "Piece Look", false},
      {kGroupRendering, "Rendering", false},
      {kGroupOutput, "Output", true},
  };
  return groups;
}

const std::vector<ParamDef>& paramTable() {
  static const std::vector<ParamDef> table = buildTable();
  return table;
}

ParamValue readField(const ParamDef& def, Settings& settings, ParamKind* foundKind) {
  Reader reader;
  def.bind(reader, settings);
  if (foundKind != nullptr) *foundKind = reader.kind;
  return reader.value;
}

void writeField(const ParamDef& def, const ParamValue& value, Settings& settings) {
  Writer writer(def, value);
  def.bind(writer, settings);
}

std::uint64_t settingsKey(const Settings& settings, const char* except) {
  Settings copy = settings;  // the binders take fields by reference
  KeyBuilder key(0x73657474696e6773ull);
  for (const ParamDef& def : paramTable()) {
    if (std::strcmp(def.name, except) == 0) continue;
    const ParamValue value = readField(def, copy);
    key.add(value.v).add(value.text);
  }
  return key.value();
}

double lengthScale(double frameHeight) {
  return frameHeight > 0 && std::isfinite(frameHeight) ? frameHeight / kLengthReferenceLines : 1.0;
}

double toCanonical(ParamUnit unit, double value, double frameHeight) {
  const double k = lengthScale(frameHeight);
  switch (unit) {
    case ParamUnit::Plain:
      return value;
    case ParamUnit::Length:
      return value * k;
    case ParamUnit::Area:
      return value * k * k;
  }
  return value;
}

double fromCanonical(ParamUnit unit, double value, double frameHeight) {
  const double k = lengthScale(frameHeight);
  switch (unit) {
    case ParamUnit::Plain:
      return value;
    case ParamUnit::Length:
      return value / k;
    case ParamUnit::Area:
      return value / (k * k);
  }
  return value;
}

double effectSeconds(double frame, double startFrame, double framesPerSecond) {
  return (frame - startFrame) / framesPerSecond;
}

double chooseFrameRate(double instanceRate, double outputClipRate) {
  for (double rate : {instanceRate, outputClipRate}) {
    if (std::isfinite(rate) && rate > 0) return rate;
  }
  return 24.0;
}

}  // namespace crackfx::ofx
