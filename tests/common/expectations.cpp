#include "expectations.h"

#include <algorithm>
#include <regex>
#include <sstream>

namespace lightshop::test_support {

std::vector<Expectation> parse_expectations(const std::string& text, const std::string& comment) {
  std::vector<Expectation> out;
  std::istringstream lines(text);
  std::string line;
  uint32_t number = 0;
  const std::string marker = comment + "~";
  static const std::regex pattern(
      R"(^~(\^*|v?)\s*(?:(error|warning)\[([A-Z]+[0-9]+)\]|(note))(?:@([0-9]+))?:?\s*(.*)$)");
  while (std::getline(lines, line)) {
    ++number;
    for (size_t at = line.find(marker); at != std::string::npos;) {
      size_t next = line.find(marker, at + marker.size());
      std::string piece = line.substr(
          at + comment.size(), next == std::string::npos ? std::string::npos : next - at - comment.size());
      at = next;
      std::smatch m;
      if (!std::regex_search(piece, m, pattern)) continue;
      Expectation e;
      std::string shift = m[1];
      e.line = shift == "v" ? number + 1 : number - uint32_t(shift.size());
      e.severity = m[4].matched ? std::string(m[4]) : std::string(m[2]);
      e.code = m[3];
      e.column = m[5].matched ? uint32_t(std::stoul(m[5])) : 0;
      e.fragment = m[6];
      while (!e.fragment.empty() && (e.fragment.back() == ' ' || e.fragment.back() == '\r'))
        e.fragment.pop_back();
      out.push_back(e);
    }
  }
  return out;
}

std::vector<Produced> produced_in(const DiagnosticList& diagnostics, const SourceManager& sources,
                                  FileId file) {
  std::vector<Produced> produced;
  const SourceFile& source = sources.file(file);
  for (const Diagnostic& d : diagnostics.all()) {
    if (d.span.file != file) continue;
    LineColumn at = source.position(d.span.begin);
    produced.push_back(
        {at.line, at.column, d.severity == Severity::Error ? "error" : "warning", d.code, d.message});
    for (const DiagnosticNote& note : d.notes) {
      if (note.has_span && note.span.file != file) continue;
      LineColumn note_at = note.has_span ? source.position(note.span.begin) : LineColumn{at.line, 0};
      produced.push_back({note_at.line, note.has_span ? note_at.column : 0, "note", "", note.message});
    }
  }
  return produced;
}

std::vector<std::string> mismatches(const std::vector<Expectation>& expected,
                                    const std::vector<Produced>& produced) {
  std::vector<std::string> out;
  std::vector<bool> matched(expected.size(), false);
  for (const Produced& p : produced) {
    bool found = false;
    for (size_t i = 0; i < expected.size() && !found; ++i) {
      const Expectation& e = expected[i];
      if (matched[i] || e.line != p.line || e.column != p.column || e.code != p.code ||
          e.severity != p.severity || p.message.find(e.fragment) == std::string::npos)
        continue;
      matched[i] = found = true;
    }
    if (!found)
      out.push_back("unexpected at " + std::to_string(p.line) + ":" + std::to_string(p.column) + ": " +
                    p.severity + (p.code.empty() ? "" : "[" + p.code + "]") + ": " + p.message);
  }
  for (size_t i = 0; i < expected.size(); ++i) {
    const Expectation& e = expected[i];
    if (e.column == 0 && e.severity != "note")
      out.push_back("the expectation at line " + std::to_string(e.line) + " gives no column (`@COL`)");
    if (!matched[i])
      out.push_back("expected " + e.severity + (e.code.empty() ? "" : "[" + e.code + "]") + " at " +
                    std::to_string(e.line) + ":" + std::to_string(e.column) + " (" + e.fragment + ")");
  }
  return out;
}

std::vector<std::filesystem::path> files_in(const std::filesystem::path& folder,
                                            const std::string& extension) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.path().extension() == extension) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace lightshop::test_support
