#include "sim/io/provenance.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <ctime>

#include "models/common/isa.hpp"
#include "sim/kernel/build_info.hpp"

namespace blursim::io {

std::uint64_t peak_rss_bytes() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0;
  return static_cast<std::uint64_t>(usage.ru_maxrss) * 1024u;  // Linux reports KiB
}

Provenance current_provenance(std::string config_hash, std::uint64_t seed) {
  Provenance p;
  p.blursim_version = kernel::build_version();
  p.git_revision = kernel::build_git_revision();
  p.config_hash = std::move(config_hash);
  p.seed = seed;
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) == 0) p.host = host;
  p.isa = std::string(isa_name(active_isa()));
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", &utc);
  p.started_utc = stamp;
  p.peak_rss_bytes = peak_rss_bytes();  // so far; a run updates it at the end
  return p;
}

}  // namespace blursim::io
