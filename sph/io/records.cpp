#include "sph/io/records.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace sph::io {

RecordFile::RecordFile(const std::string& path, bool keep_comment_lines) : path_(path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, ""}, "cannot open file for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  parse(ss.str(), keep_comment_lines);
}

RecordFile::RecordFile(const std::string& name, const std::string& text, bool keep_comment_lines)
    : path_(name) {
  parse(text, keep_comment_lines);
}

void RecordFile::parse(const std::string& text, bool keep_comment_lines) {
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    Record r;
    r.line = number;
    auto hash = line.find('#');
    std::string body = line.substr(0, hash);
    if (hash != std::string::npos) r.comment = line.substr(hash + 1);
    std::istringstream fields(body);
    std::string tok;
    while (fields >> tok) r.tokens.push_back(tok);
    if (r.tokens.empty() && !(keep_comment_lines && hash != std::string::npos)) continue;
    records_.push_back(std::move(r));
  }
}

void RecordFile::fail(const Record& r, const std::string& field, const std::string& msg) const {
  throw InputError(where(r, field), msg);
}

void RecordFile::require_fields(const Record& r, std::size_t n, const std::string& what) const {
  if (r.tokens.size() < n) {
    std::ostringstream os;
    os << "expected " << n << " fields (" << what << "), found " << r.tokens.size();
    fail(r, "", os.str());
  }
}

double RecordFile::number(const Record& r, std::size_t index, const std::string& field) const {
  if (index >= r.tokens.size()) fail(r, field, "missing value");
  double v;
  if (!parse_double(r.tokens[index], v)) {
    std::string tok = r.tokens[index];
    std::string lower;
    for (char c : tok) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower.find("nan") != std::string::npos || lower.find("inf") != std::string::npos)
      fail(r, field, "'" + tok + "' is not a finite number");
    fail(r, field, "'" + tok + "' is not a number");
  }
  return v;
}

long RecordFile::integer(const Record& r, std::size_t index, const std::string& field) const {
  if (index >= r.tokens.size()) fail(r, field, "missing value");
  long v;
  if (!parse_long(r.tokens[index], v)) fail(r, field, "'" + r.tokens[index] + "' is not an integer");
  return v;
}

const std::string& RecordFile::word(const Record& r, std::size_t index,
                                    const std::string& field) const {
  if (index >= r.tokens.size()) fail(r, field, "missing value");
  return r.tokens[index];
}

}  // namespace sph::io
