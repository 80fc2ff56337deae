// Recognition clusters (assembly/recognition.hpp, `werkbank assembly recognise`): a cluster
// parses to parts that recognition takes or refuses. Large clusters are only parsed (the
// search is exponential in the parts by design).
#include "../fuzz_target.hpp"
#include "werkbank/assembly/recognition.hpp"

using namespace werkbank::assembly;

WERKBANK_FUZZ_TARGET(cluster) {
  auto cluster = parse_cluster(input, "fuzz.json");
  if (cluster && cluster->parts.size() <= 6) (void)recognise(*cluster);
}
