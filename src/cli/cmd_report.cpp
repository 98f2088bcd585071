// `stwo report`: one self-contained interactive HTML page (docs/FORMATS.md).
#include <iostream>

#include "stwo/io/files.hpp"
#include "stwo/io/result_file.hpp"
#include "stwo/report/report.hpp"

#include "commands.hpp"
#include "common.hpp"

namespace stwo::cli {
namespace {

int cmd_report(const std::vector<std::string>& files, const std::string& out) {
  refuse_directory_output(out, "report.html");
  for (const std::string& f : files) refuse_same_file(out, f, "result file " + f);
  std::vector<ReportInput> inputs;
  for (const std::string& f : files) inputs.push_back({f, load_result_file(f)});
  const std::string page = report_html(inputs);
  write_file_atomic(out, page);
  std::cout << "wrote " << out << " (" << count(static_cast<long long>(inputs.size()), "result") << ", "
            << page.size() / 1024 << " KiB; open it in a browser, it needs no network)\n";
  return 0;
}

}  // namespace

void add_report_command(CLI::App& app, Action& action) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("report", geo_command_description("report"));
  cmd->add_option("results", *files, "Result JSON files of one scenario (e.g. one per method)")->required();
  cmd->add_option("--out", *out, "HTML file to write (atomically)")->required();
  cmd->callback([&action, files, out] { action = [files, out] { return cmd_report(*files, *out); }; });
}

}  // namespace stwo::cli
