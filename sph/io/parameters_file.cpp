#include "sph/io/parameters_file.h"

#include <cstdio>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

#include "sph/io/atomic_file.h"
#include "sph/io/book_files.h"
#include "sph/io/records.h"

namespace sph::io {

namespace {

std::string value_text(const ParameterField& f, Parameters& p) {
  std::ostringstream os;
  configure_stream(os);
  os << std::setprecision(10);
  switch (f.kind) {
    case FieldKind::Real: os << *f.real(p); break;
    case FieldKind::Integer: os << *f.integer(p); break;
    case FieldKind::Text: os << "'" << *f.text(p) << "'"; break;
  }
  return os.str();
}

void line(std::ostream& os, const std::string& value, const std::string& key,
          const std::string& rest) {
  os << std::left << std::setw(18) << value << ' ' << std::setw(9) << key << ' ' << rest << '\n';
}

std::string unquote(const std::string& s) {
  if (s.size() >= 2 && (s.front() == '\'' || s.front() == '"') && s.back() == s.front())
    return s.substr(1, s.size() - 2);
  return s;
}

}  // namespace

void write_parameters(const std::string& path, const Parameters& params,
                      const std::string& provenance, const std::string& from) {
  Parameters p = params;
  AtomicFile f(path);
  std::ostream& os = f.stream();
  line(os, std::to_string(p.particle_count), "N", "particle count [-]");
  line(os, std::to_string(mode_value(p.mode)), mode_family(p.mode),
       "mode: NNB 1 water, 2 Bingham soil; EP 1 elastic, 2 Drucker-Prager, 3 Modified Cam-Clay");
  for (const ParameterField& fld : parameter_table()) {
    if (!field_applies(fld, p.mode)) continue;
    line(os, value_text(fld, p), fld.key, std::string(fld.description) + " [" + fld.unit + "]");
  }
  line(os, std::to_string(p.tracks.size()), "NTRACK", "tracked particles (STEP.DAT) [-]");
  for (const Track& t : p.tracks) line(os, std::to_string(t.id), "TRACK", t.label);
  line(os, std::to_string(p.gauges.size()), "NGAUGE", "force gauges (FORCE.DAT) [-]");
  for (std::size_t k = 0; k < p.gauges.size(); ++k)
    line(os, std::to_string(k + 1), "GAUGE", p.gauges[k]);
  if (!p.shake_record_t.empty()) {
    line(os, std::to_string(p.shake_record_t.size()), "NSHAKE",
         "recorded base acceleration along x, rows 't SHAKE a': t [s] from SHAKET0, a [m/s2]");
    char buf[64];
    for (std::size_t k = 0; k < p.shake_record_t.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.17g", p.shake_record_a[k]);
      char tb[32];
      std::snprintf(tb, sizeof tb, "%.17g", p.shake_record_t[k]);
      line(os, tb, "SHAKE", buf);
    }
  }
  if (!p.soil_materials.empty()) {
    line(os, std::to_string(p.soil_materials.size()), "NSOIL",
         "soil layers, rows 'M SOIL n k': material M, porosity n [-], permeability k [m/s]");
    char buf[80];
    for (const Parameters::SoilMaterial& e : p.soil_materials) {
      std::snprintf(buf, sizeof buf, "%.17g %.17g", e.porosity, e.permeability);
      line(os, std::to_string(e.material), "SOIL", buf);
    }
  }
  // The end marker: a 2.dat cut short (a full disk, a copy stopped half way) is refused instead
  // of read with its tracks and gauges silently missing.
  line(os, std::to_string(p.particle_count), "END", "end of 2.dat: the particle count again");
  os << "# " << provenance << '\n';
  if (!from.empty()) os << "# from: " << from << '\n';
  f.commit();
}

Parameters read_parameters(const std::string& path) {
  if (is_book_parameters(path)) return read_book_parameters(path);
  RecordFile file(path);
  const auto& recs = file.records();
  Parameters p;
  if (recs.size() < 2) throw InputError({path, 0, ""}, "expected at least the N and mode lines");
  auto key_of = [&](const Record& r) -> std::string {
    if (r.tokens.size() < 2) file.fail(r, "", "expected 'value NAME [description]'");
    return r.tokens[1];
  };
  std::size_t k = 0;
  if (key_of(recs[k]) != "N") file.fail(recs[k], "N", "first line must be the particle count N");
  p.particle_count = file.integer(recs[k], 0, "N");
  if (p.particle_count <= 0) file.fail(recs[k], "N", "particle count must be positive");
  ++k;
  {
    const Record& r = recs[k];
    std::string fam = key_of(r);
    long v = file.integer(r, 0, fam);
    if (!mode_from_code(fam, v, p.mode))
      file.fail(r, fam, "unknown mode '" + fam + " = " + std::to_string(v) +
                            "' (NNB 1, 2 or EP 1, 2, 3)");
    ++k;
  }
  std::map<std::string, const ParameterField*> by_key;
  for (const ParameterField& f : parameter_table()) by_key[f.key] = &f;
  std::set<std::string> seen;
  for (; k < recs.size(); ++k) {
    const Record& r = recs[k];
    std::string key = key_of(r);
    if (key == "NTRACK" || key == "TRACK" || key == "NGAUGE" || key == "GAUGE" || key == "NSHAKE" ||
        key == "SHAKE" || key == "NSOIL" || key == "SOIL" || key == "END")
      break;
    auto it = by_key.find(key);
    if (it == by_key.end()) file.fail(r, key, "unknown parameter name");
    const ParameterField& f = *it->second;
    if (!field_applies(f, p.mode))
      file.fail(r, key, std::string("does not apply to mode ") + mode_family(p.mode) + " = " +
                            std::to_string(mode_value(p.mode)));
    if (!seen.insert(key).second) file.fail(r, key, "given twice");
    switch (f.kind) {
      case FieldKind::Real: *f.real(p) = file.number(r, 0, key); break;
      case FieldKind::Integer: *f.integer(p) = file.integer(r, 0, key); break;
      case FieldKind::Text: *f.text(p) = unquote(r.tokens[0]); break;
    }
  }
  for (const ParameterField& f : parameter_table())
    if (field_applies(f, p.mode) && f.required_in_scene && !seen.count(f.key))
      throw InputError({path, 0, f.key}, std::string("missing (") + f.description + ")");
  auto read_list = [&](const char* count_key, const char* item_key, auto&& add) {
    if (k >= recs.size()) return;
    const Record& r = recs[k];
    if (key_of(r) != count_key) return;
    long n = file.integer(r, 0, count_key);
    if (n < 0) file.fail(r, count_key, "must not be negative");
    ++k;
    for (long c = 0; c < n; ++c, ++k) {
      if (k >= recs.size())
        throw InputError({path, 0, item_key}, std::string(count_key) + " says " +
                                                  std::to_string(n) + " but the file ends");
      const Record& ri = recs[k];
      if (key_of(ri) != item_key)
        file.fail(ri, item_key, std::string("expected a ") + item_key + " line");
      long value = file.integer(ri, 0, item_key);
      std::string label;
      for (std::size_t t = 2; t < ri.tokens.size(); ++t) label += (t > 2 ? " " : "") + ri.tokens[t];
      add(ri, value, label);
    }
  };
  read_list("NTRACK", "TRACK", [&](const Record&, long id, const std::string& label) {
    p.tracks.push_back({static_cast<int>(id), label});
  });
  read_list("NGAUGE", "GAUGE", [&](const Record& r, long index, const std::string& label) {
    if (index != static_cast<long>(p.gauges.size()) + 1)
      file.fail(r, "GAUGE", "gauges must be numbered 1, 2, ... in order");
    p.gauges.push_back(label.empty() ? "gauge" + std::to_string(index) : label);
  });
  // A count line, then its rows 'value KEY value' (form, for the messages): add(row) each.
  auto read_rows = [&](const char* count_key, const char* row_key, const char* form,
                       std::size_t fields, long least, const char* too_few, auto&& add) {
    if (k >= recs.size() || key_of(recs[k]) != count_key) return;
    const long n = file.integer(recs[k], 0, count_key);
    if (n < least) file.fail(recs[k], count_key, too_few);
    ++k;
    for (long c = 0; c < n; ++c, ++k) {
      if (k >= recs.size() || key_of(recs[k]) != row_key)
        throw InputError({path, k < recs.size() ? recs[k].line : 0, row_key},
                         std::string(count_key) + " says " + std::to_string(n) + " rows " + form +
                             "; row " + std::to_string(c + 1) + " is not one");
      file.require_fields(recs[k], fields, form);
      add(recs[k]);
    }
  };
  read_rows("NSHAKE", "SHAKE", "'t SHAKE a'", 3, 2, "a record needs at least two rows",
            [&](const Record& r) {
              p.shake_record_t.push_back(file.number(r, 0, "SHAKE t"));
              p.shake_record_a.push_back(file.number(r, 2, "SHAKE a"));
            });
  read_rows("NSOIL", "SOIL", "'M SOIL n k'", 4, 1, "must be at least 1 (leave the line out for none)",
            [&](const Record& r) {
              Parameters::SoilMaterial e;
              e.material = static_cast<int>(file.integer(r, 0, "SOIL material"));
              e.porosity = file.number(r, 2, "SOIL n");
              e.permeability = file.number(r, 3, "SOIL k");
              p.soil_materials.push_back(e);
            });
  if (k >= recs.size())
    throw InputError({path, recs.back().line, "END"},
                     "the file ends without its last line 'N END': it was cut short (the lines "
                     "after this one are missing), or written before 2.dat had that line (run "
                     "discretize again)");
  if (key_of(recs[k]) != "END") file.fail(recs[k], key_of(recs[k]), "unexpected line");
  if (file.integer(recs[k], 0, "END") != p.particle_count)
    file.fail(recs[k], "END", "must repeat the particle count N = " +
                                  std::to_string(p.particle_count) + " of line " +
                                  std::to_string(recs.front().line));
  if (k + 1 < recs.size()) file.fail(recs[k + 1], key_of(recs[k + 1]), "line after END");
  auto problems = check_parameters(p);
  if (!problems.empty()) {
    std::string msg = "invalid parameters:";
    for (const auto& s : problems) msg += "\n  " + s;
    throw InputError({path, 0, ""}, msg);
  }
  return p;
}

}  // namespace sph::io
