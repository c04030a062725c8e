name: paper
description: >-
  DS with a 1k-quad cache against AAS with a 64-quad cache (HPG 2012) on the three benchmark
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
points:
  supersample: {shading.mode: supersample}
  DS 1k: {shading.mode: ds, cache.capacity_quads: 1024}
  DS 64: {shading.mode: ds, cache.capacity_quads: 64}
  AAS 64: {shading.mode: aas, cache.capacity_quads: 64}
  AAS unbounded: {shading.mode: aas, cache.capacity_quads: 1048576}
reference: {shading.mode: supersample}
ratios:
  - [AAS 64, DS 1k]
  - [AAS 64, AAS unbounded]
  - [DS 64, DS 1k]
parts:
  miss_curves:
    sweep: ../sweeps/miss_curves.yaml
    set: {frame.width: 1280, frame.height: 720, frame.spp: 16}
  accuracy:
    sweep: ../sweeps/accuracy_cost.yaml
    set: {frame.width: 1280, frame.height: 720}
    reference: {shading.mode: supersample, frame.spp: 64, timing.mode: functional}
variants:
  quick:
    description: a quarter of the pixels (640x360, 16 spp), for the README's main command
    set: {frame.width: 640, frame.height: 360}
