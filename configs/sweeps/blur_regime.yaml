# The blur-regime map: where does AAS with a 64-quad cache shade fewer quads than DS with 1,024,
# and at what image error? On the four parametric scenes of traces/scenes/regime/ (a patterned
# plane filling the view in triangles of about 8 or 128 px^2 at 640x360, translating sideways
# or moving towards the camera: a zoom, whose motion diverges from the image centre), the
# motion and the defocus are scaled together over a 4 x 4 grid (effects.shutter_scale and
# effects.aperture_scale 0, 1, 2 and 4: up to 64 px of motion and a 16 px CoC radius at
# 640x360), each point shaded with DS 1k, AAS 64 and supersampling (the reference of the image
# error): 4 x 16 x 3 = 192 points. The plot `regime-map` draws the ratios AAS 64 / DS 1k of
# shaded quads and of RMSE as heat maps over the measured motion and CoC (frame.blur.*), with
# the bundled scenes placed on them by their own blur regime when they are in the same study.
# The paper study runs it as its `regime` part (at 640x360 and at 1280x720).
#   .venv/bin/python -m blursim sweep configs/sweeps/blur_regime.yaml --out out/sweeps/blur_regime
#   .venv/bin/python -m blursim plot regime-map out/sweeps/blur_regime
name: blur_regime
base: ../base.yaml
set:
  frame.width: 640
  frame.height: 360
  frame.spp: 16
scenes:
  - ../../traces/scenes/regime/translate_small.yaml
  - ../../traces/scenes/regime/translate_large.yaml
  - ../../traces/scenes/regime/zoom_small.yaml
  - ../../traces/scenes/regime/zoom_large.yaml
axes:
  effects.shutter_scale: [0, 1, 2, 4]
  effects.aperture_scale: [0, 1, 2, 4]
zip:
  - {shading.mode: [supersample, ds, aas], cache.capacity_quads: [null, 1024, 64]}
# The configurations of a point that differ only in their shading and caches share one
# rasterization (run --variants); their sim.wall_seconds is then the group's, which this sweep
# does not plot.
share_rasterization: true
