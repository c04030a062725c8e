# What does accuracy cost in time?
#
# Every shading configuration of the headline (supersampling, DS with 1,024 and 64 quads, AAS
# with 64) at 1, 4, 16 and 64 visibility samples per pixel, each run functionally and with the
# cycle-level timing model (timing.mode), on the three benchmark scenes: 4 x 4 x 2 x 3 = 96 points.
# Its figure (plot kind `accuracy`) puts each configuration's image error against its simulated
# frame time (`frame_time_ms` in cycle mode, `cycles.estimate` in functional mode) and against
# the simulator's wall time, with the Pareto front per scene: what more samples buy, what
# decoupled shading saves, and what cycle-level fidelity costs over the functional run.
# The paper study (configs/studies/paper.yaml) runs this file as its `accuracy` part and compares
# every point with one ground truth per scene, the supersampled image at 64 spp; run on its own,
# as a sweep, each point is compared with the supersampled point of its own spp instead.
#
#   .venv/bin/python -m blursim sweep configs/sweeps/accuracy_cost.yaml   # out/sweeps/accuracy_cost/
#   .venv/bin/python -m blursim plot accuracy out/sweeps/accuracy_cost
name: accuracy_cost
base: ../base.yaml
set:
  frame.width: 320
  frame.height: 180
  output.heatmap: true
scenes:
  - ../../traces/scenes/courtyard.yaml
  - ../../traces/scenes/subd.yaml
  - ../../traces/scenes/arena.yaml
axes:
  frame.spp: [1, 4, 16, 64]
  timing.mode: [functional, cycle]
zip:
  - {shading.mode: [supersample, ds, ds, aas], cache.capacity_quads: [null, 1024, 64, 64]}
