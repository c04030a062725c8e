# The headline study of Vaidyanathan et al. (HPG 2012), on our six benchmark scenes: how much do
# shading and the memoization cache shrink when the shading grid follows the blur? The first
# three (courtyard, subd, arena) are the original stand-ins; citadel, subd11 and arena_blur are
# blur-heavy in the paper's manner (strong, visible motion and defocus; citadel is a sequence of
# eight frames). The report's Scenes table gives each one's blur regime (frame.blur.*).
#
# Headline part (this file's own sweep): eight configurations per scene at 1280x720, 16 spp (the
# scenes' own resolution):
#   supersample    every covered sample shaded: the reference the other images are compared with
#   DS 1k          decoupled sampling (1-px grid) with a 1,024-quad LRU cache: the paper's baseline
#   DS 64          the same with a 64-quad cache: what DS loses when the cache shrinks 16x
#   AAS 64         AAS (motion-aligned, blur-sized grid) with a 64-quad cache: the proposal
#   AAS unbounded  AAS with a cache larger than the frame's working set (the study checks that
#                  cache.evictions is 0): the floor the 64-quad cache is measured against
#   AAS split 64   a what-if beyond the paper (MODEL.md §5.6): AAS with its bounds taken per
#                  sub-triangle of a primitive longer than aas.split_px (32 px), with a 64-quad
#                  cache: does the per-primitive bound lose on big triangles whose motion diverges?
#   CPS 64         a what-if after the paper (MODEL.md §5.7): coarse pixel shading (Vaidyanathan
#                  et al. 2014), a screen-aligned rate from 1x1 to 4x4 px per primitive, chosen
#                  from the AAS bounds, with a 64-quad cache: what the finite set of rates costs
#   TSS 64         a what-if after the paper (MODEL.md §5.8): texture-space shading, cells that
#                  are texels of the primitive's texture coordinates at a power-of-two level per
#                  lookup, sized by the same bounds, with a 64-quad cache: what shading off the
#                  screen's lattice costs
# miss_curves part: configs/sweeps/miss_curves.yaml (capacities 16 to 16,384, DS, AAS, CPS and
# texture space, the same six scenes) at the same size, so its points at 64 and 1,024 quads are the headline's own.
# accuracy part: configs/sweeps/accuracy_cost.yaml (the headline's configurations at 1, 4, 16 and
# 64 spp, functional and cycle-level, on the first three scenes), every point compared with the
# 64-spp supersampled image: image error against simulated frame time and against wall time.
# noise part: configs/sweeps/noise_bias.yaml (supersample, DS 1k and AAS 64 at 16 spp with three
# seeds on subd11 and arena_blur): each configuration's noise over seeds apart from its bias.
# regime part: configs/sweeps/blur_regime.yaml at 8 spp (DS 1k, AAS 64 and supersampling over a
# 4 x 4 grid of motion and defocus on four parametric scenes): the blur-regime map, with the six
# benchmark scenes placed on it by their own blur regime.
# The miss-curve, noise and regime parts measure image error by RMSE (and PSNR) alone
# (`flip: false`): their figures do not show FLIP, the slow part of the image errors (about
# 0.3 CPU-s a 640x360 pair: the miss curves' 230 pairs were a fifth of the quick study's time).
#
#   .venv/bin/python -m blursim study configs/studies/paper.yaml                  # full, ~15-30 min
#   .venv/bin/python -m blursim study configs/studies/paper.yaml --variant quick  # 640x360, ~5-8 min
#
# writes, under out/studies/paper (or paper-quick): headline.csv, headline_ratios.csv and
# headline.md (shaded quads, shading rate, hit rate, reshade factor, RMSE, PSNR and FLIP against
# the supersampled image, wall time; the ratios below), figures/ and report.html / report.md.
name: paper
description: >-
  DS with a 1k-quad cache against AAS with a 64-quad cache (HPG 2012) on the six benchmark
  scenes
base: ../base.yaml
set:
  frame.width: 1280
  frame.height: 720
  frame.spp: 16
  output.heatmap: true
scenes:
  - ../../traces/scenes/courtyard.yaml
  - ../../traces/scenes/subd.yaml
  - ../../traces/scenes/arena.yaml
  - ../../traces/scenes/citadel.yaml
  - ../../traces/scenes/subd11.yaml
  - ../../traces/scenes/arena_blur.yaml
points:
  supersample: {shading.mode: supersample}
  DS 1k: {shading.mode: ds, cache.capacity_quads: 1024}
  DS 64: {shading.mode: ds, cache.capacity_quads: 64}
  AAS 64: {shading.mode: aas, cache.capacity_quads: 64}
  AAS unbounded: {shading.mode: aas, cache.capacity_quads: 1048576}
  AAS split 64: {shading.mode: aas_split, cache.capacity_quads: 64}
  CPS 64: {shading.mode: cps, cache.capacity_quads: 64}
  TSS 64: {shading.mode: texture_space, cache.capacity_quads: 64}
reference: {shading.mode: supersample}
ratios:
  - [AAS 64, DS 1k]
  - [AAS 64, AAS unbounded]
  - [DS 64, DS 1k]
  - [AAS split 64, DS 1k]
  - [CPS 64, DS 1k]
  - [TSS 64, DS 1k]
parts:
  miss_curves:
    sweep: ../sweeps/miss_curves.yaml
    set: {frame.width: 1280, frame.height: 720, frame.spp: 16}
    flip: false
  accuracy:
    sweep: ../sweeps/accuracy_cost.yaml
    set: {frame.width: 1280, frame.height: 720}
    reference: {shading.mode: supersample, frame.spp: 64, timing.mode: functional}
  noise:
    sweep: ../sweeps/noise_bias.yaml
    set: {frame.width: 1280, frame.height: 720}
    reference: {shading.mode: supersample, frame.spp: 64}
    flip: false
  regime:
    sweep: ../sweeps/blur_regime.yaml
    set: {frame.width: 1280, frame.height: 720, frame.spp: 8}
    flip: false
variants:
  quick:
    description: a quarter of the pixels (640x360, 16 spp), for the README's main command
    set: {frame.width: 640, frame.height: 360}
