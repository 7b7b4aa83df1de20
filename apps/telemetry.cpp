#include "apps/telemetry.hpp"

#include <array>
#include <charconv>
#include <stdexcept>

namespace quadsim {

namespace {

constexpr const char* kColumns =
    "t,x,y,z,vx,vy,vz,phi,theta,psi,p,q,r,w1,w2,w3,w4,U1,U2,U3,U4,w1_cmd,w2_cmd,w3_cmd,w4_cmd,"
    "x_ref,y_ref,z_ref,phi_ref,theta_ref,psi_ref,contact";

void append_row(std::string& line, const LogRow& row) {
  const auto put = [&](double v) {
    append_number(line, v);
    line += ',';
  };
  const auto put3 = [&](const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) put(v[i]);
  };
  const auto put4 = [&](const Eigen::Vector4d& v) {
    for (int i = 0; i < 4; ++i) put(v[i]);
  };
  put(row.t_s);
  put3(row.state.p_W);
  put3(row.state.v_W);
  put3(row.eta);
  put3(row.state.w_B);
  put4(row.w_rad_s);
  put4(row.U);
  put4(row.w_cmd_rad_s);
  put3(row.reference.p_W);
  put(row.reference.eta_d.x());
  put(row.reference.eta_d.y());
  put(psi_reference_rad(row.reference));
  line += row.in_contact ? "1\n" : "0\n";
}

}  // namespace

std::filesystem::path partial_path(const std::filesystem::path& file) {
  // Appending piecewise: GCC 12 warns falsely (-Wrestrict) on "." + std::string.
  std::string name(".");
  name += file.filename().string();
  name += ".partial";
  return file.parent_path() / name;
}

double psi_reference_rad(const Reference& r) { return r.attitude_direct ? r.eta_d.z() : r.psi_rad; }

void append_number(std::string& out, double v) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  out.append(buffer.data(), result.ptr);
}

TelemetryWriter::TelemetryWriter(std::filesystem::path file) : file_(std::move(file)), partial_(partial_path(file_)) {
  out_.open(partial_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write " + partial_.string());
  out_ << kColumns << '\n';
}

TelemetryWriter::~TelemetryWriter() {
  if (out_.is_open()) close_and_rename();
}

void TelemetryWriter::append(std::span<const LogRow> rows) {
  std::string text;
  for (const LogRow& row : rows) append_row(text, row);
  out_ << text;
  out_.flush();
}

bool TelemetryWriter::close_and_rename() noexcept {
  out_.close();
  std::error_code ec;
  std::filesystem::rename(partial_, file_, ec);
  return !ec && !out_.fail();
}

void TelemetryWriter::finish() {
  if (!close_and_rename()) throw std::runtime_error("cannot write " + file_.string());
}

}  // namespace quadsim
