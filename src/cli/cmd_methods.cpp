// `stwo methods`: the method registry (stwo/search/method_registry.hpp) as a
// table or as JSON; `stwo reproduce` writes the JSON as OUT/methods.json for
// the report builder.
#include <iomanip>
#include <iostream>
#include <sstream>

#include "stwo/search/method_registry.hpp"

#include "common.hpp"

namespace stwo::cli {

nlohmann::json method_table_json() {
  nlohmann::json rows = nlohmann::json::array();
  for (const MethodInfo& i : kMethods)
    rows.push_back({{"name", i.name},
                    {"label", i.label},
                    {"load_feedback", i.load_feedback},
                    {"reads_load", i.reads_load},
                    {"one_pass", i.one_pass},
                    {"paper", i.paper},
                    {"bookable", i.bookable}});
  return rows;
}

namespace {

std::string method_table_text() {
  std::ostringstream out;
  out << std::left << std::setw(13) << "name" << std::setw(28) << "label"
      << "properties\n";
  for (const MethodInfo& i : kMethods) {
    std::string props = i.load_feedback ? "load feedback" : i.reads_load ? "background load only" : "no load feedback";
    if (!i.one_pass) props += ", re-plans in rounds";
    if (i.paper) props += ", paper";
    if (!i.bookable) props += ", not bookable by stwo serve";
    out << std::setw(13) << i.name << std::setw(28) << i.label << props << "\n";
  }
  return out.str();
}

}  // namespace

void add_methods_command(CLI::App& app, Action& action) {
  auto format = std::make_shared<std::string>("table");
  auto* cmd = app.add_subcommand("methods", "List the planning methods, their labels and properties");
  cmd->add_option("--format", *format, "table | json")->check(CLI::IsMember({"table", "json"}))->capture_default_str();
  cmd->callback([&action, format] {
    action = [format] {
      std::cout << (*format == "json" ? method_table_json().dump(2) + "\n" : method_table_text());
      return 0;
    };
  });
}

}  // namespace stwo::cli
