#include "sim/pipeline/pipeline_stats.hpp"

namespace blursim::pipeline {

PipelineStats::PipelineStats(stats::Registry& r)
    : frames(r.counter("frame.count", "frames", "frames rendered")),
      pixels(r.counter("frame.pixels", "px", "W·H, summed over frames")),
      spp(r.counter("frame.spp", "samples", "visibility samples per pixel")),
      samples(r.counter("frame.samples", "samples", "W·H·spp, summed over frames")),
      effects_motion(r.counter("frame.effects.motion", "frames",
                               "frames in which motion blur is simulated (time is sampled)")),
      effects_defocus(r.counter("frame.effects.defocus", "frames",
                                "frames in which defocus blur is simulated (the lens is sampled)")),
      triangles(r.counter("raster.triangles", "triangles", "triangles submitted")),
      culled_near(r.counter("raster.triangles_culled.near", "triangles",
                            "every vertex at or behind the near plane at both shutter ends")),
      culled_offscreen(r.counter("raster.triangles_culled.offscreen", "triangles",
                                 "conservative bounds outside the viewport")),
      culled_degenerate(r.counter("raster.triangles_culled.degenerate", "triangles",
                                  "coincident vertices at both shutter ends (zero area always)")),
      tiles(r.counter("raster.tiles", "tiles", "screen tiles visited by the traversal")),
      sample_tests(r.counter("raster.sample_tests", "tests", "coverage tests of samples")),
      samples_skipped(r.counter("raster.samples_skipped", "samples",
                                "samples skipped untested by the per-tile time and lens intervals")),
      samples_covered(r.counter("raster.samples_covered", "samples", "coverage tests that hit")),
      samples_backfacing(r.counter("raster.samples_backfacing", "samples",
                                   "covered samples culled as back-facing (per-sample orientation)")),
      tests_2d(r.counter("raster.tests_by_path.2d", "tests", "tests of static, in-focus triangles")),
      tests_time(r.counter("raster.tests_by_path.time", "tests", "tests with motion only")),
      tests_lens(r.counter("raster.tests_by_path.lens", "tests", "tests with defocus only")),
      tests_5d(r.counter("raster.tests_by_path.5d", "tests", "tests with motion and defocus")),
      ste(r.value("raster.ste", "1", "sample test efficiency: samples_covered / sample_tests")),
      depth_passed(r.counter("depth.passed", "samples", "covered samples nearer than the depth buffer")),
      depth_failed(r.counter("depth.failed", "samples", "covered samples failing the LESS depth test")),
      lookups(r.counter("shading.lookups", "samples",
                        "shading requests: samples that passed the depth test")),
      quads_shaded(r.counter("shading.quads_shaded", "quads",
                             "2×2 quads sent to the shaders (cache misses; in supersample mode, "
                             "shaded samples / 4 rounded up)")),
      invocations(r.counter("shading.invocations", "lanes",
                            "shader invocations = 4·quads_shaded (supersample: shaded samples)")),
      rate(r.value("shading.rate", "invocations/px", "shading.invocations / frame.pixels")),
      unique_quads(r.counter("shading.unique_quads", "quads", "distinct quad keys requested")),
      reshade_factor(r.value("shading.reshade_factor", "1",
                             "quads_shaded / unique_quads: 1 means no quad was shaded twice")),
      helper_lanes(r.counter("shading.helper_lanes", "lanes",
                             "shaded lanes whose cell centre lies outside the primitive")),
      ref_fallbacks(r.counter("shading.ref_fallbacks", "triangles",
                              "triangles with a vertex behind the near plane at every reference "
                              "time: shaded at each sample's own position")),
      ref_time_moved(r.counter("shading.ref_time_moved", "triangles",
                               "triangles whose reference time moved from t_ref to a shutter end "
                               "because a vertex was behind the near plane at t_ref")),
      cache_hits(r.counter("cache.hits", "lookups", "lookups that found a valid entry")),
      cache_misses(r.counter("cache.misses", "lookups", "lookups that allocated and shaded a quad")),
      cache_evictions(r.counter("cache.evictions", "entries", "valid entries replaced")),
      cache_hit_rate(r.value("cache.hit_rate", "1", "hits / lookups")),
      aas_primitives(r.counter("aas.primitives", "triangles",
                               "triangles given an AAS grid (aas mode; not culled before shading)")),
      aas_anisotropic(r.counter("aas.anisotropic", "triangles",
                                "AAS triangles whose spacings differ along and across the motion "
                                "(their grid follows the motion direction)")),
      aas_spacing_par(r.histogram("aas.spacing_par", "px",
                                  "AAS cell spacing d∥ along the motion, per triangle", 1.0, 65.0,
                                  128)),
      aas_spacing_perp(r.histogram("aas.spacing_perp", "px",
                                   "AAS cell spacing d⊥ across the motion, per triangle", 1.0,
                                   65.0, 128)),
      aas_motion_fallbacks(r.counter("aas.motion_fallbacks", "triangles",
                                     "moving AAS triangles with a vertex at or behind the near "
                                     "plane at t = 0 or 1: no motion reduction")),
      aas_isotropic_fallbacks(r.counter("aas.isotropic_fallbacks", "triangles",
                                        "moving AAS triangles whose hull of vertex motions "
                                        "contains 0 (rotation, zoom): no common direction, no "
                                        "motion reduction")),
      aas_setup_ops(r.counter("aas.setup_ops", "operations",
                              "arithmetic operations of the AAS setup (+ − × ÷ √ min max abs "
                              "compare), summed over triangles")),
      aas_setup_ops_per_triangle(r.value("aas.setup_ops_per_triangle", "operations/triangle",
                                         "aas.setup_ops / aas.primitives (the paper quotes "
                                         "about 100)")),
      image_rmse(r.value("image.rmse", "linear RGB",
                         "root-mean-square error against output.reference_image (RGB, all "
                         "pixels); null without a reference")),
      image_psnr(r.value("image.psnr", "dB",
                         "10·log10(1 / MSE) against output.reference_image (peak 1.0 linear); "
                         "null without a reference or for identical images")) {}

}  // namespace blursim::pipeline
