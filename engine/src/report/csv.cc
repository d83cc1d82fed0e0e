#include "report/csv.h"

#include "core/errors.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>

namespace haptex::report {

const std::vector<double>& NumericTable::at(const std::string& name) const {
  const auto it = columns.find(name);
  if (it == columns.end()) throw InputError("no column '" + name + "'");
  return it->second;
}

bool parse_double(const std::string& text, double& value) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  while (begin < end && (*begin == ' ' || *begin == '\t')) ++begin;
  while (end > begin && (end[-1] == ' ' || end[-1] == '\t' || end[-1] == '\r')) --end;
  if (begin == end) return false;
  if (*begin == '+') ++begin;
  const auto r = std::from_chars(begin, end, value);
  return r.ec == std::errc() && r.ptr == end;
}

namespace {

// Splits one line of plain numeric cells (no quoting in these files).
bool parse_numeric_line(const std::string& line, std::vector<double>& cells, size_t& bad_cell) {
  cells.clear();
  const char* p = line.data();
  const char* end = p + line.size();
  if (end > p && end[-1] == '\r') --end;
  while (true) {
    const char* comma = static_cast<const char*>(std::memchr(p, ',', static_cast<size_t>(end - p)));
    const char* cell_end = comma ? comma : end;
    double v = std::numeric_limits<double>::quiet_NaN();
    const char* b = p;
    if (b < cell_end && *b == '+') ++b;
    const auto r = std::from_chars(b, cell_end, v);
    if (r.ec != std::errc() || r.ptr != cell_end) {
      if (b != cell_end) {  // an empty cell is a missing value (NaN); anything else is an error
        bad_cell = cells.size();
        return false;
      }
      v = std::numeric_limits<double>::quiet_NaN();
    }
    cells.push_back(v);
    if (!comma) break;
    p = comma + 1;
  }
  return true;
}

std::vector<std::string> split_header(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cell);
      cell.clear();
    } else if (c != '\r') {
      cell += c;
    }
  }
  out.push_back(cell);
  return out;
}

}  // namespace

std::vector<std::string> stream_numeric_csv(
    const std::string& path, const std::function<void(const std::vector<std::string>&)>& on_header,
    const std::function<bool(const std::vector<double>&)>& row) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": missing or unreadable");
  std::string line;
  if (!std::getline(in, line) || line.empty()) throw InputError(path + ": empty file (no header line)");
  const std::vector<std::string> header = split_header(line);
  if (on_header) on_header(header);
  std::vector<double> cells;
  cells.reserve(header.size());
  size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    size_t bad = 0;
    if (!parse_numeric_line(line, cells, bad))
      throw InputError(path + ":" + std::to_string(line_no) + ": column " +
                       (bad < header.size() ? header[bad] : std::to_string(bad + 1)) + ": not a number");
    if (cells.size() != header.size()) {
      // a run killed mid-write leaves a partial last line: stop there rather than refuse the run
      if (in.peek() == std::char_traits<char>::eof()) break;
      throw InputError(path + ":" + std::to_string(line_no) + ": " + std::to_string(cells.size()) +
                       " cells, the header has " + std::to_string(header.size()));
    }
    if (!row(cells)) break;
  }
  return header;
}

NumericTable read_numeric_csv(const std::string& path, const std::function<bool(const std::string&)>& keep) {
  NumericTable table;
  std::vector<std::vector<double>*> targets;
  auto on_header = [&](const std::vector<std::string>& names) {
    table.header = names;
    for (const std::string& name : names)
      targets.push_back((!keep || keep(name)) && !table.columns.count(name) ? &table.columns[name] : nullptr);
  };
  auto on_row = [&](const std::vector<double>& cells) {
    for (size_t c = 0; c < cells.size(); ++c)
      if (targets[c]) targets[c]->push_back(cells[c]);
    ++table.rows;
    return true;
  };
  stream_numeric_csv(path, on_header, on_row);
  return table;
}

std::vector<std::vector<std::string>> parse_csv_text(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string cell;
  bool quoted = false, any = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
      continue;
    }
    if (c == '"') {
      quoted = true;
      any = true;
    } else if (c == ',') {
      row.push_back(cell);
      cell.clear();
      any = true;
    } else if (c == '\n') {
      row.push_back(cell);
      rows.push_back(row);
      row.clear();
      cell.clear();
      any = false;
    } else if (c != '\r') {
      cell += c;
      any = true;
    }
  }
  if (any || !cell.empty() || !row.empty()) {
    row.push_back(cell);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace haptex::report
