# bpm: broadband airfoil self-noise (Brooks, Pope and Marcolini, NASA RP-1218,
# 1989).  The model of a blade section is here and tested; the stage's main
# (loads/1 in, sphere/1 bands out) is not written yet, so only its tests build.
