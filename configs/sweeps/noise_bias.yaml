# Noise and bias apart: how much of each configuration's image error is noise (it changes from
# seed to seed) and how much is bias (it stays)? The paper credits AAS with "less noise due to
# the low-pass filter"; this measures it. Each configuration runs with three seeds on the two
# blur-heavy scenes whose blur is the strongest per pixel (subd11, arena_blur), and is compared
# with the 64-spp supersampled image of the same seed (the paper study's `noise` part names that
# reference; run alone, a point is compared with the supersampled point of its own spp, as any
# sweep's are); the report's "Noise and bias" table
# (analysis/blursim/noise_bias.py, MODEL.md §11.1) takes each configuration's variance over
# the seeds apart from its bias against the mean of the references. 2 x 3 x 4 = 24 points.
#   .venv/bin/python -m blursim sweep configs/sweeps/noise_bias.yaml    # out/sweeps/noise_bias/
#   .venv/bin/python -m blursim report out/sweeps/noise_bias
name: noise_bias
base: ../base.yaml
set:
  frame.width: 320
  frame.height: 180
scenes:
  - ../../traces/scenes/subd11.yaml
  - ../../traces/scenes/arena_blur.yaml
seeds: 3
zip:
  - shading.mode: [supersample, supersample, ds, aas]
    frame.spp: [64, 16, 16, 16]
    cache.capacity_quads: [null, null, 1024, 64]
# The configurations of a point that differ only in their shading and caches share one
# rasterization (run --variants); their sim.wall_seconds is then the group's, which this sweep
# does not plot.
share_rasterization: true
