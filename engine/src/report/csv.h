// Readers for the run directory's CSV files: numeric tables (timeseries.csv, tactile.csv; "nan"
// and "inf" allowed) and text tables with RFC 4180 quoting (the sweep's summary.csv).
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace haptex::report {

// Column-major numeric table; only the columns the filter accepted are stored.
struct NumericTable {
  std::vector<std::string> header;          // every column of the file, in order
  std::map<std::string, std::vector<double>> columns;  // the kept ones
  size_t rows = 0;
  bool has(const std::string& name) const { return columns.count(name) != 0; }
  // @throws InputError when the column is not there.
  const std::vector<double>& at(const std::string& name) const;
};

// Reads a numeric CSV with a header line. `keep(name)` selects the columns to store (all when
// empty). @throws InputError naming the file (and line) when it is missing, empty or has a row of
// another width or a cell that is not a number.
NumericTable read_numeric_csv(const std::string& path,
                              const std::function<bool(const std::string&)>& keep = {});

// Streams a numeric CSV row by row without storing it: `header(names)` is called once, then
// `row(values)` with every cell of each data row; return false to stop. Returns the header.
// @throws InputError as read_numeric_csv.
std::vector<std::string> stream_numeric_csv(
    const std::string& path, const std::function<void(const std::vector<std::string>&)>& header,
    const std::function<bool(const std::vector<double>&)>& row);

// A CSV text as rows of cells (RFC 4180: quoted cells, doubled quotes, newlines inside quotes).
std::vector<std::vector<std::string>> parse_csv_text(const std::string& text);

// Parses a whole cell as a double; false for empty or partial text.
bool parse_double(const std::string& text, double& value);

}  // namespace haptex::report
