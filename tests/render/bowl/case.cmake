# The bowl (hollow, after the paper's Fig. 8) at 320x180. The references in ref/ come from:
#   crackfx demo bowl --size 320x180 --frames 30,53,108 --out OUT --quiet
# frame 30: the front half cracked through, the back half cracking (2D crack phase);
# frame 53: two frames after the release, the shards falling (3D, shadows fading in);
# frame 108: the shards at rest on the floor.
set(CASE_SCENE bowl)
set(CASE_ARGS --size 320x180)
set(CASE_FRAMES 30 53 108)
set(CASE_THRESHOLDS -fail 0.004 -failpercent 0.02 -hardfail 0.012)
# Crack speed 5% faster than the scene's (90 px/s at this size): frame 30 must fail the
# comparison, or the thresholds would not see a crack grown a few pixels further.
set(CASE_NUDGE crackSpeed 94.5)
set(CASE_NUDGE_FRAME 30)
