// Small writers for the run directory: atomic whole-file writes, a buffered CSV writer that
// formats doubles with the shortest round-trip representation (so equal runs give equal bytes),
// and a JSON-lines event log.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace haptex {

// Writes `text` to `path` through a temporary file and rename, so readers never see half a file.
// @throws InputError when the file cannot be written.
void write_file_atomically(const std::string& path, std::string_view text);

// Creates `path` and its parents. @throws InputError naming the path on failure.
void make_directories(const std::string& path);

// Buffered CSV: set the header once, then append rows of doubles. Nothing allocates per row
// once the buffer has grown to its working size.
class CsvWriter {
 public:
  CsvWriter() = default;
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  // Opens `path` for writing (a disabled writer when `path` is empty).
  void open(const std::string& path, const std::vector<std::string>& columns);
  bool enabled() const { return file_ != nullptr; }
  size_t columns() const { return num_columns_; }
  // `values` must hold columns() numbers. NaN is written as "nan".
  void write_row(const double* values);
  void close();

 private:
  void flush_buffer();
  char* put_cached(char* out, char* end, double value);
  // Text of recently written values (quantised tactile pressures, indices and sizes repeat from
  // row to row): direct-mapped on the value's bits, filled by std::to_chars, so the bytes are the
  // same as formatting every number.
  struct CachedText {
    unsigned long long bits = 0;
    unsigned char length = 0;  // 0: empty
    char text[23] = {};
  };
  std::vector<CachedText> cache_;
  std::FILE* file_ = nullptr;
  std::string path_;
  size_t num_columns_ = 0;
  std::vector<char> buffer_;
  size_t used_ = 0;
};

// Appends one JSON object per line.
class EventLog {
 public:
  ~EventLog();
  void open(const std::string& path);
  bool enabled() const { return file_ != nullptr; }
  // `json_object` is a complete JSON object without a trailing newline.
  void write(std::string_view json_object);
  void close();

 private:
  std::FILE* file_ = nullptr;
};

// Shortest round-trip text of a double ("0.1", "1e-05", "nan", "inf").
std::string format_double(double value);

}  // namespace haptex
