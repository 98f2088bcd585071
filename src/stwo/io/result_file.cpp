#include "stwo/io/result_file.hpp"

#include "stwo/io/files.hpp"

namespace stwo {

LoadedResult load_result_file(const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_text_file(path));
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path + ": malformed JSON (" + e.what() + ")");
  }
  try {
    return result_from_json(j);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
}

void check_result_complete(const LoadedResult& r) {
  const int bs_count = static_cast<int>(r.scenario.base_stations.size());
  for (std::size_t k = 0; k < r.uavs.size(); ++k) {
    const UavPlan& u = r.uavs[k];
    const std::string who = "uavs[" + std::to_string(k) + "] (id " + std::to_string(u.id) + ")";
    const std::size_t steps = u.nodes.size();
    if (steps == 0 || u.serving.size() != steps || r.reported_rsrp[k].size() != steps ||
        u.arrival - u.departure + 1 != static_cast<int>(steps) || u.departure < 0)
      throw InputError(who + ": path, serving_bs and rsrp_dbm need one entry per step departure..arrival");
    for (int b : u.serving)
      if (b < 0 || b >= bs_count)
        throw InputError(who + ": serving_bs " + std::to_string(b) + " is not a base station");
  }
  if (r.reported_link_loads.size() != r.scenario.links.size())
    throw InputError("links: expected one entry per scenario link");
}

}  // namespace stwo
