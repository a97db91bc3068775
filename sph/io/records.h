#pragma once
// A shared tokenizer for every text format of the project. It reads a file into records
// (one per non-blank line, '#' to end of line is a comment) and converts fields with the
// file, line and field name attached, so that every reader can report exactly what is wrong.
#include <string>
#include <vector>

#include "sph/core/parse_number.h"

#include "sph/core/error.h"

namespace sph::io {

struct Record {
  int line = 0;                      // 1-based line number in the file
  std::vector<std::string> tokens;   // whitespace-separated fields, comment removed
  std::string comment;               // text after '#', without the '#'
};

class RecordFile {
 public:
  // Reads the whole file; throws InputError(file, 0) if it cannot be opened.
  explicit RecordFile(const std::string& path, bool keep_comment_lines = false);
  // Parses text held in memory (tests, and files already read).
  RecordFile(const std::string& name, const std::string& text, bool keep_comment_lines);

  const std::string& path() const { return path_; }
  const std::vector<Record>& records() const { return records_; }

  Where where(const Record& r, const std::string& field) const { return {path_, r.line, field}; }
  [[noreturn]] void fail(const Record& r, const std::string& field, const std::string& msg) const;

  // Field conversion: a finite double / an integer; the message names the field.
  double number(const Record& r, std::size_t index, const std::string& field) const;
  long integer(const Record& r, std::size_t index, const std::string& field) const;
  const std::string& word(const Record& r, std::size_t index, const std::string& field) const;
  // Throws unless the record has at least / exactly n fields.
  void require_fields(const Record& r, std::size_t n, const std::string& what) const;

 private:
  void parse(const std::string& text, bool keep_comment_lines);
  std::string path_;
  std::vector<Record> records_;
};

}  // namespace sph::io
