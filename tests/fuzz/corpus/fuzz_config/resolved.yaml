scene: scene.yaml
seed: 1
frame:
  width: 160
  height: 90
  spp: 4
effects:
  motion: auto
  defocus: auto
  aperture_scale: 1.0
  shutter_scale: 1.0
sampling:
  pattern: sobol
  shutter_shape: scene
  shutter_taper: 0.25
  aperture_shape: scene
  aperture_taper: 0.25
raster:
  tile_size: 8
  traversal: row_major
  tile_bounds: true
  backface_cull: false
shading:
  mode: ds
  t_ref: 0.5
  ds_spacing: 1.0
aas:
  epsilon: 0.1
  max_spacing: 8.0
cache:
  capacity_quads: 1024
  ways: 0
  policy: lru
  raster_units: 1
  unit_tile_px: 64
resolve:
  filter: box
  radius: 0.5
timing:
  mode: functional
  clock_mhz: 1000.0
  input_assembler:
    triangles_per_cycle: 1
  setup:
    cycles_per_triangle: 1
    alu_width: 16
  rasterizer:
    sample_tests_per_cycle: 32
  depth:
    samples_per_cycle: 32
  mapper:
    lookups_per_cycle: 8
    hit_latency: 4
    pending_limit: 64
  shader:
    cores: 12
    simd_lanes: 32
    latency: 24
    quads_in_flight: 256
  rop:
    samples_per_cycle: 16
  fifo:
    ia_setup: 16
    setup_raster: 16
    raster_depth: 16
    depth_mapper: 16
    mapper_shader: 32
    mapper_rop: 16
    latency: 1
  timeline: false
  timeline_start: 0
  timeline_end: 200000
output:
  image: true
  heatmap: false
  sample_count_map: false
  cache_trace: false
  reference_image: ""
host:
  threads: 0
