// A cache variant's resolve (functional_pipeline.hpp), once its colours differ from the main
// run's: with the 1-px box (the fast path), only the output rows that one of its differing
// samples reaches are its own; every other row is the main run's, which has added the same
// samples in the same order. A citadel miss curve's variants differ in a few pixels, and each
// resolved its whole frame from the first difference on: a tenth of the group's time.
// Any other filter reaches further: there the variant resolves every row itself, as a copy of
// the main run's resolve from its first difference.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "sim/io/image.hpp"
#include "sim/pipeline/sample_buffers.hpp"
#include "sim/pipeline/streamed_resolve.hpp"

namespace blursim::pipeline {

class VariantResolve {
 public:
  // From the first band in which the variant's colours differ; `main` has added the bands above.
  explicit VariantResolve(const StreamedResolve& main);

  // The held rows with the variant's colours in `buffers`, before `main` adds them with its
  // own: `changed` lists the held samples whose colours differ from the main run's.
  void add_rows(const SampleBuffers& buffers, const StreamedResolve& main,
                std::span<const std::size_t> changed);
  // R, G, B (linear), once every row is added to both.
  io::Image image(const StreamedResolve& main) const;

 private:
  StreamedResolve own_;
  bool by_rows_;                // the box filter: only the rows in `own_rows_` are own_'s
  std::vector<bool> own_rows_;  // per output row
};

}  // namespace blursim::pipeline
