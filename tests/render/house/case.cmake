# The house (solid, after the paper's Fig. 9) at 320x180. The references in ref/ come from:
#   crackfx demo house --size 320x180 --frames 18,34,108 --out OUT --quiet
# frame 18: both halves cracking, the front's lines older and wider (2D crack phase);
# frame 34: seven frames after the release, the walls collapsing (3D);
# frame 108: the low pile, every piece at rest (by frame 96 at this size, from 82 at 960x540).
set(CASE_SCENE house)
set(CASE_ARGS --size 320x180)
set(CASE_FRAMES 18 34 108)
set(CASE_THRESHOLDS -fail 0.004 -failpercent 0.02 -hardfail 0.012)
# The second impact a frame later than the scene's (0.3 s at this size and every other): the
# back half's cracks at frame 18 move, and the comparison must fail.
set(CASE_NUDGE impact2Start 0.342)
set(CASE_NUDGE_FRAME 18)
