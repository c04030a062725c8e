# The timed model (timing.mode: cycle) on the courtyard scene at 320x180, 4 spp, with a timeline
# of the first 50,000 cycles. The timing.* defaults describe one GPC of a 2012 Kepler GK104 (see
# `blursim info`); override one with --set, e.g. --set timing.shader.cores=6.
include: base.yaml
scene: scene.yaml
frame: {width: 320, height: 180, spp: 4}
timing:
  mode: cycle
  clock_mhz: 1000
  timeline: true
  timeline_start: 0
  timeline_end: 50000
