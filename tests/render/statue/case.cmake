# The statue (solid, outline with holes, after the paper's Fig. 10) at 320x180. The
# references in ref/ come from:
#   crackfx demo statue --size 320x180 --frames 18,38,108 --out OUT --quiet
# frame 18: the figure and plinth cracking, the back half starting (2D crack phase);
# frame 38: seven frames after the release, the figure falling onto the plinth (3D);
# frame 108: the pieces at rest.
set(CASE_SCENE statue)
set(CASE_ARGS --size 320x180)
set(CASE_FRAMES 18 38 108)
set(CASE_THRESHOLDS -fail 0.004 -failpercent 0.02 -hardfail 0.012)
# Another release seed than the scene's (6): the same pieces get other random bursts and
# spins, so mid-fall (frame 38) must fail the comparison.
set(CASE_NUDGE releaseSeed 7)
set(CASE_NUDGE_FRAME 38)
