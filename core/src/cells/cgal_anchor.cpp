// Keeps crackfx_geometry a valid library whatever src/cells/cgal/ holds.
namespace crackfx::detail {
int cgalAnchor() {
  return 0;
}
}  // namespace crackfx::detail
