#include <fstream>
#include <sstream>

#include "quadsim/scenario/batch/detail/junit.hpp"
#include "quadsim/world/output_file.hpp"

namespace quadsim::detail {

namespace {

std::string xml_escaped(std::string_view s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void write_case(std::ostream& out, const JUnitCase& c) {
  out << "    <testcase classname=\"" << xml_escaped(c.classname) << "\" name=\"" << xml_escaped(c.name) << "\" file=\""
      << xml_escaped(c.file) << "\"";
  if (c.time_s) out << " time=\"" << *c.time_s << "\"";
  out << ">\n";
  if (c.failure) {
    out << "      <failure message=\"" << xml_escaped(c.failure->first) << "\">" << xml_escaped(c.failure->second)
        << "</failure>\n";
  }
  if (c.error) {
    out << "      <error message=\"" << xml_escaped(c.error->first) << "\">" << xml_escaped(c.error->second)
        << "</error>\n";
  }
  out << "    </testcase>\n";
}

}  // namespace

void write_junit_file(const std::filesystem::path& file, const std::string& suite, const std::vector<JUnitCase>& cases) {
  std::ostringstream body;
  std::size_t failures = 0, errors = 0;
  std::optional<double> time_s;
  for (const JUnitCase& c : cases) {
    failures += c.failure ? 1 : 0;
    errors += c.error ? 1 : 0;
    if (c.time_s) time_s = time_s.value_or(0.0) + *c.time_s;
    write_case(body, c);
  }
  if (file.has_parent_path()) create_output_directory(file.parent_path());  // as --out DIR is
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw OutputError("cannot write JUnit file " + file.string());
  std::ostringstream attributes;
  attributes << "name=\"" << xml_escaped(suite) << "\" tests=\"" << cases.size() << "\" failures=\"" << failures
             << "\" errors=\"" << errors << "\"";
  if (time_s) attributes << " time=\"" << *time_s << "\"";
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<testsuites " << attributes.str() << ">\n"
      << "  <testsuite " << attributes.str() << ">\n"
      << body.str() << "  </testsuite>\n</testsuites>\n";
  if (!out.flush()) throw OutputError("cannot write JUnit file " + file.string());
}

}  // namespace quadsim::detail
