#include "stwo/report/report.hpp"

#include "stwo/report/report_assets.hpp"

namespace stwo {
namespace {

// Replaces the one occurrence of `marker` in the page template.
void fill(std::string& page, std::string_view marker, std::string_view content) {
  const auto at = page.find(marker);
  if (at == std::string::npos) throw std::logic_error("report template lacks " + std::string(marker));
  page.replace(at, marker.size(), content);
}

}  // namespace

std::string script_safe_json(const nlohmann::json& j) {
  // ensure_ascii turns U+2028/U+2029 (and all non-ASCII) into \u escapes; <, >
  // and & can then occur only inside strings, where \u003c etc. mean the same.
  const std::string text = j.dump(-1, ' ', true);
  std::string out;
  out.reserve(text.size() + text.size() / 16);
  for (char c : text) {
    switch (c) {
      case '<':
        out += "\\u003c";
        break;
      case '>':
        out += "\\u003e";
        break;
      case '&':
        out += "\\u0026";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string report_html(const std::vector<ReportInput>& inputs) {
  const std::string data = script_safe_json(report_data(inputs));
  std::string page(report_assets::page_html);
  // Data last: the assets are ours, the data may contain anything (escaped).
  fill(page, "/*@STWO_CSS@*/", report_assets::report_css);
  fill(page, "/*@STWO_JS_MAP@*/", report_assets::report_map_js);
  fill(page, "/*@STWO_JS_PANELS@*/", report_assets::report_panels_js);
  fill(page, "@STWO_DATA@", data);
  return page;
}

}  // namespace stwo
