// Identity of the one image effect in CrackFX.ofx.bundle, as hosts see it.
#pragma once

namespace crackfx::ofx {

inline constexpr const char* kPluginIdentifier = "org.crackfx.CartoonCrackShatter";
inline constexpr const char* kPluginLabel = "Cartoon Crack & Shatter";
inline constexpr const char* kPluginShortLabel = "Crack Shatter";
inline constexpr const char* kPluginGrouping = "crackfx";
inline constexpr const char* kPluginDescription =
    "Cracks a hand-drawn object along cartoon crack lines that grow from impact points, then "
    "shatters it into thick pieces that fall onto a virtual ground and pile up (Liao & Yu "
    "2012). Connect the plate to Source and the object's front-half and back-half mattes.";

// Bump the major version when results or parameters change in a way that breaks saved scripts
// and projects (a parameter renamed, removed or re-meant; the same settings giving different
// pixels): hosts keep the old major for old projects. Bump the minor for compatible additions.
inline constexpr unsigned kPluginVersionMajor = 1;
inline constexpr unsigned kPluginVersionMinor = 0;
inline constexpr const char* kPluginVersionLabel = "1.0";

}  // namespace crackfx::ofx
