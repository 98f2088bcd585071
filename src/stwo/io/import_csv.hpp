// CSV records with their line numbers, parsed by GDAL's CSV reader (quotes,
// embedded delimiters and newlines per RFC 4180).
#pragma once

#include <string>
#include <vector>

namespace stwo {

struct CsvRecord {
  int line = 0;  // 1-based line where the record starts
  std::vector<std::string> fields;
};

// Every non-blank record of the file; throws InputError when it cannot be read.
std::vector<CsvRecord> read_csv_records(const std::string& path);

}  // namespace stwo
