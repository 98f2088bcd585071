// Plans the paper's default scenario with STWO through the installed library and prints what
// `stwo plan` reports for it (tests/install/consumer_test.sh compares the two).
// Usage: stwo_consumer [UAVS]   (UAVS: regenerate that many UAVs, as `stwo plan --uavs UAVS`)
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "stwo/model/metrics.hpp"
#include "stwo/model/default_scenario.hpp"
#include "stwo/model/world.hpp"
#include "stwo/search/planners.hpp"

int main(int argc, char** argv) {
  try {
    stwo::Scenario scenario = stwo::default_scenario();
    if (argc > 1) {
      const int uavs = std::atoi(argv[1]);
      if (uavs <= 0) {
        std::fprintf(stderr, "stwo_consumer: UAVS must be a positive number, got \"%s\"\n", argv[1]);
        return 2;
      }
      scenario.uav_generator->count = uavs;
      stwo::regenerate_uavs(scenario);
    }
    const stwo::World world(scenario);
    const stwo::PlanResult plan = stwo::plan(world, stwo::Method::Stwo);
    const stwo::Metrics metrics = stwo::compute_metrics(world, plan.uavs);
    double total_cost = 0;
    for (const stwo::UavPlan& uav : plan.uavs) total_cost += uav.cost;
    // %.17g: every bit of the double, so that the test can compare it with the result file exactly.
    std::printf("%s: %zu UAVs planned, total cost %.17g, peak load %.17g\n", stwo::method_name(plan.method).c_str(),
                plan.uavs.size(), total_cost, metrics.peak_load);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stwo_consumer: %s\n", e.what());
    return 1;
  }
}
