// NumPy .npy files of records (format version 1.0, a structured dtype, little-endian), written
// and read without NumPy: the run directory's tactile frames (tactile.npy). numpy.load() gives a
// record array whose array fields are images, e.g. frames["p_Pa"][k] is one rows × cols frame.
//
// Why our own: the format is a 10-byte preamble, a Python-literal header and raw records; the
// Debian packages that write it (cnpy, xtensor-io) handle plain arrays, not structured dtypes, and
// a reader must reject malformed files with a located message anyway. See
// https://numpy.org/doc/stable/reference/generated/numpy.lib.format.html.
//
// Crash safety: the header's record count is rewritten every time the buffer is flushed, so a
// file cut short by a crash still loads, with the records flushed before it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace haptex {

enum class NpyType { f8, i8, i4 };  // '<f8' double, '<i8' int64, '<i4' int32

struct NpyField {
  std::string name;
  NpyType type = NpyType::f8;
  int rows = 0, cols = 0;  // 0, 0: a scalar; else a rows × cols sub-array (C order)
  size_t count() const { return rows > 0 ? static_cast<size_t>(rows) * static_cast<size_t>(cols) : 1; }
  size_t bytes() const { return count() * (type == NpyType::i4 ? 4u : 8u); }
};

// Buffered writer of one structured array. No allocation per record once open.
class NpyRecordWriter {
 public:
  NpyRecordWriter() = default;
  ~NpyRecordWriter();
  NpyRecordWriter(const NpyRecordWriter&) = delete;
  NpyRecordWriter& operator=(const NpyRecordWriter&) = delete;

  // @throws InputError naming the path when it cannot be written.
  void open(const std::string& path, const std::vector<NpyField>& fields);
  bool enabled() const { return file_ != nullptr; }
  size_t record_bytes() const { return record_bytes_; }
  // One record: `values` holds every field's values in order (sub-arrays flattened, C order),
  // as doubles; integer fields are converted (they must be integral and in range).
  void append(const double* values);
  void close();

 private:
  void flush();
  void write_header(uint64_t records);

  std::FILE* file_ = nullptr;
  std::vector<NpyField> fields_;
  size_t record_bytes_ = 0;
  std::string header_prefix_;  // the header up to the record count
  std::string header_text_;    // the whole header, its length fixed at open
  uint64_t records_written_ = 0;  // flushed to the file
  std::vector<unsigned char> buffer_;
  size_t used_ = 0;
};

// Reads a structured .npy file written by NpyRecordWriter (or by NumPy with the same kind of
// dtype: little-endian f8/i8/i4 fields, optional sub-array shapes, C order). `on_header(names)`
// gets one name per value: a scalar field's name, or "name[k]" for element k of a sub-array;
// `on_record(values)` gets each record's values as doubles; return false to stop.
// @throws InputError naming the file and what is wrong (not .npy, unsupported dtype, truncated).
void read_npy_records(const std::string& path,
                      const std::function<void(const std::vector<std::string>&)>& on_header,
                      const std::function<bool(const std::vector<double>&)>& on_record);

}  // namespace haptex
