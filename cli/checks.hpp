// Value checks for cli.hpp's programs, with messages that name the bad value
// ("--runs: must be an integer >= 1, got '0'"). CLI11 puts the option's name
// in front.
#pragma once

#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

namespace five_models::cli {

// An integer of at least `min`.
inline CLI::Validator at_least(long long min) {
  return CLI::Validator(
      [min](std::string& v) -> std::string {
        long long x = 0;
        auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
        if (ec != std::errc() || end != v.data() + v.size() || x < min)
          return "must be an integer >= " + std::to_string(min) + ", got '" + v + "'";
        return {};
      },
      "");
}

// An integer in min..max.
inline CLI::Validator between(long long min, long long max) {
  return CLI::Validator(
      [min, max](std::string& v) -> std::string {
        long long x = 0;
        auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
        if (ec != std::errc() || end != v.data() + v.size() || x < min || x > max)
          return "must be an integer in " + std::to_string(min) + ".." + std::to_string(max) + ", got '" + v + "'";
        return {};
      },
      "");
}

// A finite number greater than 0.
inline CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& v) -> std::string {
        char* end = nullptr;
        double x = std::strtod(v.c_str(), &end);
        if (v.empty() || *end != '\0' || !std::isfinite(x) || !(x > 0)) return "must be a number > 0, got '" + v + "'";
        return {};
      },
      "");
}

}  // namespace five_models::cli
