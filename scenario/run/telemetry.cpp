#include "quadsim/scenario/run/telemetry.hpp"

#include <array>
#include <algorithm>
#include <charconv>
#include <cstdint>

#include "quadsim/scenario/run/monitors.hpp"

namespace quadsim {

namespace {

// Flush to the file when the buffered text reaches this size [bytes].
constexpr std::size_t kFlushBytes = 1 << 16;

}  // namespace

std::string vehicle_file_suffix(const SimModel& model, int vehicle) {
  if (model.vehicle_count() == 1) return "";
  return "_" + model.config.vehicles[static_cast<std::size_t>(vehicle)].name;
}

std::string telemetry_file_name(const SimModel& model, int vehicle) {
  return "telemetry" + vehicle_file_suffix(model, vehicle) + ".csv";
}

const char* telemetry_columns() {
  return "t,x,y,z,vx,vy,vz,phi,theta,psi,p,q,r,w1,w2,w3,w4,U1,U2,U3,U4,w1_cmd,w2_cmd,w3_cmd,w4_cmd,"
         "x_ref,y_ref,z_ref,phi_ref,theta_ref,psi_ref,phi_cmd,theta_cmd,psi_cmd,contact";
}

void append_number(std::string& out, double v) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  out.append(buffer.data(), result.ptr);
}

TelemetryValues telemetry_values(const LogRow& row) {
  TelemetryValues out{};
  std::size_t i = 0;
  const auto put = [&](double v) { out[i++] = v; };
  const auto put_all = [&](const auto& v) {
    for (Eigen::Index k = 0; k < v.size(); ++k) put(v[k]);
  };
  put(row.t_s);
  put_all(row.state.p_W);
  put_all(row.state.v_W);
  put_all(row.eta);
  put_all(row.state.w_B);
  put_all(row.w_rad_s);
  put_all(row.U);
  put_all(row.w_cmd_rad_s);
  put_all(row.reference.p_W);
  put(row.reference.eta_d.x());
  put(row.reference.eta_d.y());
  put(psi_reference_rad(row.reference));
  put_all(row.commanded.eta_rad);
  put(row.in_contact ? 1.0 : 0.0);
  return out;
}

void append_telemetry_row(std::string& line, const LogRow& row) {
  const TelemetryValues values = telemetry_values(row);
  for (std::size_t i = 0; i + 1 < values.size(); ++i) {
    append_number(line, values[i]);
    line += ',';
  }
  line += values.back() != 0.0 ? "1\n" : "0\n";  // contact, as 0 or 1
}

CsvFile::CsvFile(std::filesystem::path file, const std::string& header) : file_(std::move(file)) {
  out_.open(file_.temp_path(), std::ios::binary | std::ios::trunc);
  if (!out_) throw OutputError("cannot write " + file_.final_path().string());
  out_ << header << '\n';
  out_.flush();
}

CsvFile::~CsvFile() {
  if (!out_.is_open()) return;
  // Not finished (an exception unwound the run): keep what was written, complete lines.
  flush();
  out_.close();
  try {
    file_.commit();
  } catch (const OutputError&) {
    // A destructor cannot report it; the temporary is gone.
  }
}

void CsvFile::append(const std::string& lines) {
  buffer_ += lines;
  if (buffer_.size() >= kFlushBytes) flush();
}

void CsvFile::append_row(std::initializer_list<double> values) {
  bool first = true;
  for (double v : values) {
    if (!first) buffer_ += ',';
    append_number(buffer_, v);
    first = false;
  }
  buffer_ += '\n';
  if (buffer_.size() >= kFlushBytes) flush();
}

void CsvFile::flush() {
  out_ << buffer_;
  out_.flush();
  buffer_.clear();
}

void CsvFile::finish() {
  flush();
  out_.close();
  if (out_.fail()) throw OutputError("cannot write " + file_.final_path().string());
  file_.commit();
}

std::string telemetry_header(const SimModel& model, int vehicle) {
  std::string header = telemetry_columns();
  for (const int i : model.vehicles[static_cast<std::size_t>(vehicle)].faults) header += ",fault_" + std::to_string(i);
  return header;
}

TelemetryWriter::TelemetryWriter(const SimModel& model, std::filesystem::path file, int vehicle)
    : VehicleCsv(std::move(file), telemetry_header(model, vehicle), vehicle),
      faults_(model.vehicles[static_cast<std::size_t>(vehicle)].faults) {}

void TelemetryWriter::on_row(int vehicle, const LogRow& row) {
  if (vehicle != vehicle_) return;
  line_.clear();
  append_telemetry_row(line_, row);
  if (!faults_.empty()) {
    line_.pop_back();  // the newline, after the fault columns instead
    for (const int i : faults_) line_ += (row.faults_active >> i) & 1U ? ",1" : ",0";
    line_ += '\n';
  }
  csv_.append(line_);
}

std::string power_file_name(const SimModel& model, int vehicle) {
  return "power" + vehicle_file_suffix(model, vehicle) + ".csv";
}

const char* power_columns() { return "t,battery_V,battery_A,soc,u1,u2,u3,u4"; }

void PowerWriter::on_row(int vehicle, const LogRow& row) {
  if (vehicle != vehicle_) return;
  const PowerState& p = row.power;
  line_.clear();
  for (double v : {row.t_s, p.supply_V, p.current_A, p.battery.soc}) {
    append_number(line_, v);
    line_ += ',';
  }
  for (int i = 0; i < 4; ++i) {
    append_number(line_, p.throttle[i]);
    line_ += i < 3 ? ',' : '\n';
  }
  csv_.append(line_);
}

PlannedOutput planned_csv(std::filesystem::path file, std::int64_t rows, std::uintmax_t row_bytes) {
  const auto count = static_cast<std::uintmax_t>(std::max<std::int64_t>(rows, 0));
  const std::uintmax_t bytes = count > UINTMAX_MAX / row_bytes ? UINTMAX_MAX : count * row_bytes;
  return {std::move(file), bytes, std::to_string(count) + " rows of ~" + std::to_string(row_bytes) + " B"};
}

}  // namespace quadsim
