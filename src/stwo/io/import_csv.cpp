#include "stwo/io/import_csv.hpp"

#include <cpl_csv.h>
#include <cpl_string.h>
#include <cpl_vsi.h>

#include <algorithm>

#include "stwo/io/files.hpp"
#include "stwo/model/scenario.hpp"

namespace stwo {

std::vector<CsvRecord> read_csv_records(const std::string& path) {
  const std::string text = read_text_file(path);  // names the file when unreadable
  VSILFILE* fp = VSIFOpenL(path.c_str(), "rb");
  if (!fp) throw InputError(path + ": cannot read");
  std::vector<CsvRecord> records;
  std::size_t counted_to = 0;  // newlines counted incrementally: files run to millions of rows
  int line = 1;
  while (true) {
    const auto offset = std::min(static_cast<std::size_t>(VSIFTellL(fp)), text.size());
    line += static_cast<int>(
        std::count(text.begin() + static_cast<long>(counted_to), text.begin() + static_cast<long>(offset), '\n'));
    counted_to = offset;
    char** fields = CSVReadParseLine3L(fp, 0, ",", true, false, false, true);
    if (!fields) break;
    CsvRecord r;
    r.line = line;
    for (char** f = fields; *f; ++f) r.fields.emplace_back(*f);
    CSLDestroy(fields);
    const bool blank =
        r.fields.empty() || (r.fields.size() == 1 && r.fields[0].find_first_not_of(" \t\r") == std::string::npos);
    if (!blank) records.push_back(std::move(r));
  }
  VSIFCloseL(fp);
  return records;
}

}  // namespace stwo
