#include "sph/core/cli.h"

#include <boost/filesystem.hpp>

#include <iostream>
#include <sstream>

#include "sph/core/error.h"
#include "sph/core/parse_number.h"

namespace sph::cli {

Parser::Parser(std::string tool, std::string synopsis, std::string description,
               std::vector<Option> options, int max_positional)
    : tool_(std::move(tool)),
      synopsis_(std::move(synopsis)),
      description_(std::move(description)),
      options_(std::move(options)),
      max_positional_(max_positional) {}

bool Parser::parse(int argc, char** argv) {
  for (int k = 1; k < argc; ++k) {
    std::string a = argv[k];
    if (a == "-h" || a == "--help") {
      std::cout << usage();
      return false;
    }
    if (a.size() > 1 && a[0] == '-' && !(a.size() > 1 && (std::isdigit(a[1]) || a[1] == '.'))) {
      std::string value;
      bool inline_value = false;
      const auto eq = a.find('=');
      if (a.rfind("--", 0) == 0 && eq != std::string::npos) {
        value = a.substr(eq + 1);
        a = a.substr(0, eq);
        inline_value = true;
      }
      const Option* opt = nullptr;
      for (const Option& o : options_)
        if (o.name == a || (!o.alias.empty() && o.alias == a)) opt = &o;
      if (!opt) {
        problems_.push_back("unknown option " + a);
        continue;
      }
      if (opt->value_name.empty()) {
        if (inline_value) problems_.push_back(a + " takes no value");
        values_[opt->name] = "1";
      } else if (inline_value) {
        values_[opt->name] = value;
      } else if (k + 1 < argc) {
        values_[opt->name] = argv[++k];
      } else {
        problems_.push_back(a + " needs a value (" + opt->value_name + ")");
      }
    } else {
      positional_.push_back(a);
    }
  }
  if (static_cast<int>(positional_.size()) > max_positional_) {
    std::ostringstream os;
    os << "too many arguments (";
    for (std::size_t k = max_positional_; k < positional_.size(); ++k)
      os << (k > std::size_t(max_positional_) ? " " : "") << positional_[k];
    os << ")";
    problems_.push_back(os.str());
  }
  return true;
}

std::string Parser::get(const std::string& name, const std::string& fallback) const {
  auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

long Parser::get_long(const std::string& name, long fallback) {
  auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  long v;
  if (!parse_long(it->second, v)) {
    problems_.push_back(name + ": '" + it->second + "' is not an integer");
    return fallback;
  }
  return v;
}

double Parser::get_double(const std::string& name, double fallback) {
  auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  double v;
  if (!parse_double(it->second, v)) {
    problems_.push_back(name + ": '" + it->second + "' is not a finite number");
    return fallback;
  }
  return v;
}

void Parser::finish() const {
  if (problems_.empty()) return;
  std::ostringstream os;
  for (std::size_t k = 0; k < problems_.size(); ++k) os << (k ? "\n" : "") << problems_[k];
  throw UsageError(os.str());
}

std::string Parser::usage() const {
  std::ostringstream os;
  os << "usage: " << tool_ << " " << synopsis_ << "\n\n" << description_ << "\n\noptions:\n";
  for (const Option& o : options_) {
    std::string left = "  " + o.name + (o.alias.empty() ? "" : ", " + o.alias) +
                       (o.value_name.empty() ? "" : " " + o.value_name);
    if (left.size() < 24) left.resize(24, ' ');
    else left += "  ";
    os << left << o.help << "\n";
  }
  os << "  -h, --help              this text\n";
  return os.str();
}

namespace {

// A folder or file operation that failed, said as what the tool was doing, the path and the
// system's reason ("cannot work in the folder /x: No such file or directory"), instead of the
// library's own text.
std::string folder_error_text(const boost::filesystem::filesystem_error& e) {
  const std::string what = e.what();
  const std::string prefix = "boost::filesystem::";
  std::string op = what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
  op = op.substr(0, op.find(':'));
  std::string doing = "cannot use";
  if (op == "current_path") doing = "cannot work in the folder";
  else if (op == "create_directory" || op == "create_directories") doing = "cannot make the folder";
  else if (op == "rename" || op == "copy_file" || op == "copy") doing = "cannot write";
  else if (op == "remove" || op == "remove_all") doing = "cannot remove";
  else if (op == "status" || op == "file_size" || op == "directory_iterator::construct") doing = "cannot read";
  std::string text = doing + " " + (e.path1().empty() ? std::string("(no path)") : e.path1().string());
  if (!e.path2().empty()) text += " (to " + e.path2().string() + ")";
  return text + ": " + e.code().message();
}

}  // namespace

int guarded_main(const std::string& tool, int (*body)(int, char**), int argc, char** argv) {
  try {
    return body(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << tool << ": " << std::string(e.what()) << "\n(" << tool << " -h for usage)\n";
    return 2;
  } catch (const InputError& e) {
    std::cerr << tool << ": error: " << e.what() << "\n";
    return 1;
  } catch (const NumericalError& e) {
    std::cerr << tool << ": stopped: " << e.what() << "\n";
    return 1;
  } catch (const boost::filesystem::filesystem_error& e) {
    std::cerr << tool << ": error: " << folder_error_text(e) << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << tool << ": error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace sph::cli
