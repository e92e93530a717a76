#include "option_checks.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>

#include "cli_output.hpp"
#include "core/file_io.hpp"

namespace candela::cli {
namespace {

// The value as the user wrote it: without the space arguments_for_parse adds.
std::string_view as_written(std::string_view text) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  return text;
}

// Built by append: GCC 12 warns falsely (-Wrestrict) on "'" + string.
std::string in_quotes(std::string_view text) {
  return std::string("'").append(as_written(text)).append("'");
}

// Whole limits in full (1000000, not 1e+06), the others as %g.
std::string number_text(double value) {
  char text[32];
  if (value == std::trunc(value) && std::fabs(value) < 1e15)
    std::snprintf(text, sizeof text, "%.0f", value);
  else
    std::snprintf(text, sizeof text, "%g", value);
  return text;
}

// A decimal number in the whole of `text` (std::from_chars: no locale, no
// leading blanks, no hex; "nan", "inf" and "infinity" parse, as non-finite).
struct ParsedNumber {
  bool is_number = false;
  double value = 0.0;
};

ParsedNumber parse_number(std::string_view text) {
  text = as_written(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return {};
  double value = 0.0;
  const char* end = text.data() + text.size();
  auto [stop, error] = std::from_chars(text.data(), end, value);
  if (stop != end) return {};
  // Out of range: overflow is ±infinity, underflow a value near 0, as strtod has it.
  if (error == std::errc::result_out_of_range)
    value = std::strtod(std::string(text).c_str(), nullptr);
  else if (error != std::errc{})
    return {};
  return {true, value};
}

// Why `text` is not a number in [low, high], or "" when it is.
std::string number_problem(const std::string& text, double low, double high,
                           const std::string& expected) {
  const ParsedNumber parsed = parse_number(text);
  if (!parsed.is_number) return in_quotes(text) + " is not a number (expected " + expected + ")";
  if (!std::isfinite(parsed.value))
    return in_quotes(text) + " is not a finite number (expected " + expected + ")";
  if (parsed.value < low || parsed.value > high)
    return in_quotes(text) + " is out of range (expected " + expected + ")";
  return {};
}

bool is_negative_word_number(std::string_view word) {
  std::string lower(word);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower == "-inf" || lower == "-infinity" || lower == "-nan";
}

}  // namespace

std::vector<std::string> arguments_for_parse(int argc, char** argv) {
  std::vector<std::string> arguments;
  for (int i = argc - 1; i >= 1; --i) {
    const bool after_option = i > 1 && argv[i - 1][0] == '-';
    arguments.emplace_back(is_negative_word_number(argv[i]) && !after_option
                               ? std::string(" ").append(argv[i])
                               : std::string(argv[i]));
  }
  return arguments;
}

std::string command_name(const CLI::App& command) {
  std::deque<std::string> names;
  for (const CLI::App* app = &command; app != nullptr; app = app->get_parent())
    names.push_front(app->get_name());
  std::string name;
  for (const std::string& part : names) name += (name.empty() ? "" : " ") + part;
  return name;
}

CLI::Validator number_in(double low, double high, const std::string& word) {
  const std::string range = number_text(low) + " to " + number_text(high);
  const std::string expected = word.empty() ? range : word + " or " + range;
  return CLI::Validator(
      [low, high, expected, word](std::string& text) {
        return !word.empty() && text == word ? std::string()
                                             : number_problem(text, low, high, expected);
      },
      (word.empty() ? "" : word + " or ") + "NUMBER in [" + number_text(low) + ", " +
          number_text(high) + "]",
      "number_in");
}

CLI::Validator positive_number(double high) {
  const std::string expected = "a number above 0, at most " + number_text(high);
  return CLI::Validator(
      [high, expected](std::string& text) {
        std::string problem = number_problem(text, -INFINITY, high, expected);
        if (problem.empty() && parse_number(text).value <= 0.0)
          problem = in_quotes(text) + " is out of range (expected " + expected + ")";
        return problem;
      },
      "NUMBER in (0, " + number_text(high) + "]", "positive_number");
}

CLI::Validator whole_number_in(long long low, long long high) {
  const std::string expected = std::to_string(low) + " to " + std::to_string(high);
  return CLI::Validator(
      [low, high, expected](std::string& text) -> std::string {
        std::string_view digits = as_written(text);
        if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
        long long value = 0;
        const char* end = digits.data() + digits.size();
        auto [stop, error] = std::from_chars(digits.data(), end, value);
        if (!digits.empty() && stop == end && error == std::errc{})
          return value < low || value > high
                     ? in_quotes(text) + " is out of range (expected " + expected + ")"
                     : std::string();
        const ParsedNumber parsed = parse_number(text);
        if (!parsed.is_number)
          return in_quotes(text) + " is not a number (expected " + expected + ")";
        if (!std::isfinite(parsed.value))
          return in_quotes(text) + " is not a finite number (expected " + expected + ")";
        if (parsed.value == std::trunc(parsed.value) || error == std::errc::result_out_of_range)
          return in_quotes(text) + " is out of range (expected " + expected + ")";
        return in_quotes(text) + " is not a whole number (expected " + expected + ")";
      },
      "INT in [" + std::to_string(low) + ", " + std::to_string(high) + "]", "whole_number_in");
}

CLI::Validator image_size() {
  return CLI::Validator(
      [](std::string& text) {
        Result<Vec2i> size = parse_size(text);
        return size ? std::string() : size.error();
      },
      "WxH", "image_size");
}

CLI::Validator writable_output(std::vector<std::string> extensions) {
  std::string description = "FILE";
  return CLI::Validator(
      [extensions = std::move(extensions)](std::string& path) -> std::string {
        if (Status writable = check_writable(path); !writable) return writable.error();
        if (extensions.empty()) return {};
        std::string extension = std::filesystem::path(path).extension().string();
        std::transform(extension.begin(), extension.end(), extension.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (std::find(extensions.begin(), extensions.end(), extension) != extensions.end())
          return {};
        std::string list;
        for (size_t i = 0; i < extensions.size(); ++i)
          list += (i == 0 ? "" : i + 1 == extensions.size() ? " or " : ", ") + extensions[i];
        return path + ": unknown output format " + in_quotes(extension) + " (expected " + list +
               ")";
      },
      description, "writable_output");
}

std::string usage_line(const CLI::App& command) {
  std::string usage = CLI::Formatter().make_usage(&command, command_name(command));
  while (!usage.empty() && usage.back() == '\n') usage.pop_back();
  return usage;
}

int usage_error(const CLI::App& command, const std::string& message) {
  std::fprintf(stderr, "%s: error: %s\n%s\n", command_name(command).c_str(), message.c_str(),
               usage_line(command).c_str());
  return kExitUsage;
}

}  // namespace candela::cli
