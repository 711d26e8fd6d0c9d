#include "shader_log.h"

#include <cstdint>
#include <optional>

namespace dermis::rhi::gl {
namespace {

// Reads an unsigned decimal at `pos`, advancing it; nothing if there is no digit.
std::optional<uint64_t> number(std::string_view text, size_t& pos) {
  const size_t start = pos;
  uint64_t value = 0;
  while (pos < text.size() && text[pos] >= '0' && text[pos] <= '9' && pos - start < 9)
    value = value * 10 + uint64_t(text[pos++] - '0');
  if (pos == start) return std::nullopt;
  return value;
}

bool consume(std::string_view text, size_t& pos, std::string_view expected) {
  if (text.substr(pos, expected.size()) != expected) return false;
  pos += expected.size();
  return true;
}

struct Location {
  uint64_t sourceString = 0;
  uint64_t line = 0;
  std::string_view message;  // the rest, e.g. "error: syntax error"
};

std::optional<Location> parseMesa(std::string_view line) {
  size_t pos = 0;
  auto source = number(line, pos);
  if (!source || !consume(line, pos, ":")) return std::nullopt;
  auto lineNumber = number(line, pos);
  if (!lineNumber || !consume(line, pos, "(") || !number(line, pos) || !consume(line, pos, "): "))
    return std::nullopt;
  return Location{*source, *lineNumber, line.substr(pos)};
}

std::optional<Location> parseNvidia(std::string_view line) {
  size_t pos = 0;
  auto source = number(line, pos);
  if (!source || !consume(line, pos, "(")) return std::nullopt;
  auto lineNumber = number(line, pos);
  if (!lineNumber || !consume(line, pos, ") : ")) return std::nullopt;
  return Location{*source, *lineNumber, line.substr(pos)};
}

// "ERROR: 0:17: 'x' : undeclared identifier" keeps its severity word, lower-cased like the other forms.
std::optional<Location> parseAmd(std::string_view line, std::string& severity) {
  size_t pos = 0;
  if (consume(line, pos, "ERROR: "))
    severity = "error: ";
  else if (consume(line, pos, "WARNING: "))
    severity = "warning: ";
  else
    return std::nullopt;
  auto source = number(line, pos);
  if (!source || !consume(line, pos, ":")) return std::nullopt;
  auto lineNumber = number(line, pos);
  if (!lineNumber || !consume(line, pos, ": ")) return std::nullopt;
  return Location{*source, *lineNumber, line.substr(pos)};
}

}  // namespace

std::string translateShaderLog(std::string_view log, std::span<const std::string> sourceFiles,
                               std::string_view fallback) {
  std::string out;
  while (!log.empty()) {
    const size_t end = log.find('\n');
    std::string_view line = log.substr(0, end);
    log = end == std::string_view::npos ? std::string_view() : log.substr(end + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;

    std::string severity;
    std::optional<Location> location = parseMesa(line);
    if (!location) location = parseNvidia(line);
    if (!location) location = parseAmd(line, severity);
    if (!out.empty()) out += '\n';
    if (!location) {
      out.append(line);
      continue;
    }
    const std::string_view file = location->sourceString < sourceFiles.size()
                                      ? std::string_view(sourceFiles[location->sourceString])
                                      : fallback;
    out.append(file).append(":").append(std::to_string(location->line)).append(": ");
    out.append(severity).append(location->message);
  }
  return out;
}

}  // namespace dermis::rhi::gl
