#include "app/config.hpp"

#include <algorithm>
#include <stdexcept>

namespace rt {

std::string_view impl_name(std::optional<Impl> impl) {
  if (!impl) return "none";
  return *impl == Impl::specialized ? "specialized" : "generic";
}

std::string_view precision_name(Precision p) {
  switch (p) {
    case Precision::f64:
      return "double";
    case Precision::f32:
      return "float";
    case Precision::long_double:
      return "long double";
  }
  return "?";
}

std::optional<Impl> parse_impl(std::string_view s) {
  if (s == "specialized") return Impl::specialized;
  if (s == "generic") return Impl::generic;
  return std::nullopt;
}

std::optional<Precision> parse_precision(std::string_view s) {
  if (s == "double") return Precision::f64;
  if (s == "float") return Precision::f32;
  return std::nullopt;
}

namespace {
std::string joined(const Config& c, char separator) {
  std::string s(c.model);
  if (c.impl) (s += separator) += impl_name(c.impl);
  (s += separator) += precision_name(c.precision);
  return s;
}
}  // namespace

std::string Config::name() const { return joined(*this, '-'); }
std::string Config::label() const { return joined(*this, ' '); }

// The tables, generated from the registry (raytracer/CMakeLists.txt):
// RT_MODEL(name, header, type, algebra, paper_row, baseline) and
// RT_CONFIG(id, model, impl, precision).
std::span<const ModelInfo> models() {
  static constexpr ModelInfo table[] = {
#define RT_MODEL(name, header, type, algebra, paper_row, baseline) {name, header, type, algebra, paper_row, baseline},
#include "rt_models.inc"
#undef RT_MODEL
  };
  return table;
}

std::span<const Config> configs() {
  static const Config table[] = {
#define RT_CONFIG(id, model, impl, precision) {model, impl, precision},
#include "rt_configs.inc"
#undef RT_CONFIG
  };
  return table;
}

const ModelInfo* find_model(std::string_view name) {
  for (const ModelInfo& m : models())
    if (m.name == name) return &m;
  return nullptr;
}

const ModelInfo& baseline_model() {
  for (const ModelInfo& m : models())
    if (m.baseline) return m;
  throw std::logic_error("the registry has no baseline model");
}

std::string model_names(std::string_view separator, std::string_view last) {
  std::string s;
  auto all = models();
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (i > 0) s += i + 1 == all.size() ? last : separator;
    s += all[i].name;
  }
  return s;
}

}  // namespace rt
