#include "sph/output/vtk_file.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <ostream>
#include <stdexcept>

#include "sph/io/atomic_file.h"
#include "sph/particles/fields.h"

namespace sph::output {

namespace {

// Little-endian bytes of the values of one DataArray, whatever the host's byte order.
class Bytes {
 public:
  explicit Bytes(std::size_t reserve) { b_.reserve(reserve); }
  void u8(std::uint8_t v) { b_.push_back(static_cast<char>(v)); }
  void u32(std::uint32_t v) { le(v, 4); }
  void i32(std::int32_t v) { le(static_cast<std::uint32_t>(v), 4); }
  void i64(std::int64_t v) { le(static_cast<std::uint64_t>(v), 8); }
  void f64(double v) {
    std::uint64_t u;
    std::memcpy(&u, &v, sizeof u);
    le(u, 8);
  }
  const std::string& str() const { return b_; }

 private:
  void le(std::uint64_t v, int n) {
    for (int k = 0; k < n; ++k) b_.push_back(static_cast<char>((v >> (8 * k)) & 0xffu));
  }
  std::string b_;
};

// RFC 4648 base64 with '=' padding, one line (VTK's own writer emits no line breaks).
std::string base64(const std::string& in) {
  static const char* const kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  const auto byte = [&in](std::size_t k) { return static_cast<std::uint32_t>(
                                               static_cast<unsigned char>(in[k])); };
  for (; i + 3 <= in.size(); i += 3) {
    const std::uint32_t w = byte(i) << 16 | byte(i + 1) << 8 | byte(i + 2);
    out += kAlphabet[w >> 18 & 63];
    out += kAlphabet[w >> 12 & 63];
    out += kAlphabet[w >> 6 & 63];
    out += kAlphabet[w & 63];
  }
  const std::size_t rest = in.size() - i;
  if (rest > 0) {
    std::uint32_t w = byte(i) << 16;
    if (rest == 2) w |= byte(i + 1) << 8;
    out += kAlphabet[w >> 18 & 63];
    out += kAlphabet[w >> 12 & 63];
    out += rest == 2 ? kAlphabet[w >> 6 & 63] : '=';
    out += '=';
  }
  return out;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// One inline binary DataArray: base64 of (UInt32 byte count, values), encoded as one stream
// as vtkXMLWriter does for uncompressed data.
// FieldData arrays also need NumberOfTuples (tuples >= 0).
void data_array(std::ostream& os, const char* type, const char* name, int components,
                const Bytes& values, long tuples = -1) {
  const std::string& v = values.str();
  if (v.size() > std::numeric_limits<std::uint32_t>::max())
    throw std::length_error(std::string("VTK output: array '") + name +
                            "' exceeds the 4 GiB a UInt32 header can describe");
  Bytes header(4);
  header.u32(static_cast<std::uint32_t>(v.size()));
  std::string all;
  all.reserve(4 + v.size());
  all += header.str();
  all += v;
  os << "        <DataArray type=\"" << type << "\"";
  os << " Name=\"" << name << "\"";
  if (components > 1) os << " NumberOfComponents=\"" << components << "\"";
  if (tuples >= 0) os << " NumberOfTuples=\"" << tuples << "\"";
  os << " format=\"binary\">\n          " << base64(all) << "\n        </DataArray>\n";
}

template <class Get>
Bytes scalars(int n, Get get) {
  Bytes b(8 * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) b.f64(get(i));
  return b;
}

template <int D>
Bytes triples(const std::vector<Vec<D>>& a) {
  Bytes b(24 * a.size());
  for (const Vec<D>& x : a) {
    b.f64(x.x);
    b.f64(x.y);
    if constexpr (D == 3) b.f64(x.z); else b.f64(0.0);
  }
  return b;
}

std::string join(const std::string& dir, const std::string& name) {
  return dir.empty() ? name : dir + "/" + name;
}

}  // namespace

VtkSeries::VtkSeries(const std::string& dir, const std::string& base, Mode mode)
    : dir_(dir), base_(base), mode_(mode) {}

template <int D>
void VtkSeries::write_frame(const ParticleSetOf<D>& s, long step, double time) {
  const bool hydro = mode_has_pressure(mode_), stressed = mode_has_stress(mode_);
  if ((hydro && !s.has_pressure()) || (stressed && !s.has_stress()))
    throw std::logic_error(std::string("VTK output: the particle set has no ") +
                           (hydro ? "pressure" : "stress") + " arrays for mode " +
                           mode_name(mode_));
  const int n = s.size();
  char name[64];
  std::snprintf(name, sizeof name, "_%05d.vtu", frames());
  const std::string file = base_ + name;

  io::AtomicFile out(join(dir_, file));
  std::ostream& os = out.stream();
  io::configure_stream(os);
  os << "<?xml version=\"1.0\"?>\n"
     << "<!-- geosph particle snapshot, mode " << mode_name(mode_) << ", " << D
     << "D, step " << step << ". Units: Points [m], velocity [m/s], rho [kg/m3], p sxx syy szz"
     << " sxy (sxz syz in 3D) pex [Pa], epsp [-], TimeValue [s] -->\n"
     << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\""
     << " header_type=\"UInt32\">\n"
     << "  <UnstructuredGrid>\n";

  os << "    <FieldData>\n";
  {
    Bytes t(8), c(8);
    t.f64(time);
    c.i64(step);
    data_array(os, "Float64", "TimeValue", 1, t, 1);
    data_array(os, "Int64", "step", 1, c, 1);
  }
  os << "    </FieldData>\n";

  os << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n << "\">\n";

  os << "      <PointData Scalars=\"rho\" Vectors=\"velocity\">\n";
  data_array(os, "Float64", "velocity", 3, triples<D>(s.v));
  // The scalar point data are the registry's VTK columns of the mode (particles/fields.h):
  // id, pmat, p (the pressure, or the mean stress of a solid), rho, the free-surface flag,
  // the stress and the plastic strain, the excess pore pressure.
  for (const FieldColumn<D>* c : columns_of<D>(mode_, kVtkFile)) {
    switch (c->kind) {
      case ValueKind::Integer: {
        Bytes b(4 * static_cast<std::size_t>(n));
        for (int i = 0; i < n; ++i) b.i32(static_cast<std::int32_t>(std::lround(c->get(s, i))));
        data_array(os, "Int32", c->name, 1, b);
        break;
      }
      case ValueKind::Flag: {
        Bytes b(static_cast<std::size_t>(n));
        for (int i = 0; i < n; ++i) b.u8(c->get(s, i) != 0.0 ? 1 : 0);
        data_array(os, "UInt8", c->name, 1, b);
        break;
      }
      case ValueKind::Real:
        data_array(os, "Float64", c->name, 1, scalars(n, [&](int i) { return c->get(s, i); }));
        break;
    }
  }
  os << "      </PointData>\n";

  os << "      <Points>\n";
  data_array(os, "Float64", "Points", 3, triples<D>(s.x));
  os << "      </Points>\n";

  // One VTK_VERTEX (type 1) per particle: connectivity i, offsets i + 1.
  os << "      <Cells>\n";
  {
    Bytes conn(4 * static_cast<std::size_t>(n)), offs(4 * static_cast<std::size_t>(n));
    Bytes types(n);
    for (int i = 0; i < n; ++i) {
      conn.i32(i);
      offs.i32(i + 1);
      types.u8(1);
    }
    data_array(os, "Int32", "connectivity", 1, conn);
    data_array(os, "Int32", "offsets", 1, offs);
    data_array(os, "UInt8", "types", 1, types);
  }
  os << "      </Cells>\n"
     << "    </Piece>\n"
     << "  </UnstructuredGrid>\n"
     << "</VTKFile>\n";
  out.commit();
  frames_.emplace_back(time, file);
}

void VtkSeries::commit() {
  io::AtomicFile out(join(dir_, base_ + ".pvd"));
  std::ostream& os = out.stream();
  io::configure_stream(os);
  os.precision(17);  // round-trips every double: the times match the .vtu TimeValue exactly
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
     << "  <Collection>\n";
  for (const auto& [time, file] : frames_)
    os << "    <DataSet timestep=\"" << time << "\" group=\"\" part=\"0\" file=\""
       << xml_escape(file) << "\"/>\n";
  os << "  </Collection>\n"
     << "</VTKFile>\n";
  out.commit();
}

template void VtkSeries::write_frame<2>(const ParticleSetOf<2>&, long, double);
template void VtkSeries::write_frame<3>(const ParticleSetOf<3>&, long, double);

}  // namespace sph::output
