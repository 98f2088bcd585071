// The ns-3 check of `stwo export --format ns2`: loads the trace with ns-3's
// own Ns2MobilityHelper, runs the simulator and, at every step time
// t * step_s, compares every node's position with the result file's path
// (computed here from the JSON, independently of the exporter). Before
// departure a node must stand at its start, after arrival at its goal.
//
//   stwo_ns3_check RESULT.json TRACE.ns2 STEP_S
#include <ns3/mobility-model.h>
#include <ns3/node-container.h>
#include <ns3/node-list.h>
#include <ns3/ns2-mobility-helper.h>
#include <ns3/simulator.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

namespace {

struct Expected {
  std::vector<std::vector<ns3::Vector>> positions;  // per UAV, per step t = 0..T_end
};

int g_checked = 0, g_failed = 0;
double g_worst = 0;

void check(ns3::Ptr<ns3::MobilityModel> model, std::size_t k, int t, ns3::Vector want) {
  const ns3::Vector got = model->GetPosition();
  const double err = std::sqrt((got.x - want.x) * (got.x - want.x) + (got.y - want.y) * (got.y - want.y) +
                               (got.z - want.z) * (got.z - want.z));
  g_worst = std::max(g_worst, err);
  ++g_checked;
  if (err > 0.01 && ++g_failed <= 10)
    std::cerr << "node " << k << " at t = " << t << ": ns-3 says (" << got.x << ", " << got.y << ", " << got.z
              << "), the path says (" << want.x << ", " << want.y << ", " << want.z << ")\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: stwo_ns3_check RESULT.json TRACE.ns2 STEP_S\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  const nlohmann::json r = nlohmann::json::parse(in);
  const double step_s = std::atof(argv[3]);
  const auto& sc = r.at("scenario");
  const double res = sc.at("grid").at("resolution_m").get<double>(), alt = sc.at("altitude_m").get<double>();
  const auto& uavs = r.at("uavs");
  int t_end = 0;
  for (const auto& u : uavs) t_end = std::max(t_end, u.at("arrival").get<int>());
  std::vector<std::vector<ns3::Vector>> want(uavs.size());
  for (std::size_t k = 0; k < uavs.size(); ++k) {
    const auto& path = uavs[k].at("path");
    const int dep = uavs[k].at("departure").get<int>();
    for (int t = 0; t <= t_end; ++t) {
      const int s = std::clamp(t - dep, 0, static_cast<int>(path.size()) - 1);
      want[k].push_back({path[s][0].get<int>() * res, path[s][1].get<int>() * res, alt});
    }
  }

  ns3::NodeContainer nodes;
  nodes.Create(static_cast<uint32_t>(uavs.size()));
  ns3::Ns2MobilityHelper trace(argv[2]);
  trace.Install();
  for (std::size_t k = 0; k < uavs.size(); ++k) {
    auto model = nodes.Get(static_cast<uint32_t>(k))->GetObject<ns3::MobilityModel>();
    if (!model) {
      std::cerr << "node " << k << " has no mobility model: the trace does not mention it\n";
      return 1;
    }
    for (int t = 0; t <= t_end; ++t)
      ns3::Simulator::Schedule(ns3::Seconds(t * step_s), &check, model, k, t, want[k][t]);
  }
  ns3::Simulator::Stop(ns3::Seconds((t_end + 1) * step_s));
  ns3::Simulator::Run();
  ns3::Simulator::Destroy();
  std::cout << g_checked << " positions of " << uavs.size() << " nodes over " << t_end + 1
            << " steps checked, worst error " << g_worst << " m, " << g_failed << " beyond 1 cm\n";
  return g_failed == 0 && g_checked > 0 ? 0 : 1;
}
