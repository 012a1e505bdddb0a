#include "command.hpp"

#include "checks.hpp"
#include "cli.hpp"

namespace five_models::cli {

Option& Option::type_name(const std::string& name) { return o_->type_name(name), *this; }
Option& Option::default_str(const std::string& text) { return o_->default_str(text), *this; }
Option& Option::capture_default() { return o_->capture_default_str(), *this; }
Option& Option::required() { return o_->required(), *this; }
Option& Option::expected(int min, int max) { return o_->expected(min, max), *this; }
Option& Option::one_per_occurrence() { return o_->allow_extra_args(false), *this; }
Option& Option::delimiter(char c) { return o_->delimiter(c), *this; }
Option& Option::at_least(long long min) { return o_->check(five_models::cli::at_least(min)), *this; }
Option& Option::between(long long min, long long max) { return o_->check(five_models::cli::between(min, max)), *this; }
Option& Option::one_of(const std::vector<std::string>& values) { return o_->check(CLI::IsMember(values)), *this; }
Option& Option::positive_number() { return o_->check(five_models::cli::positive_number()), *this; }
Option& Option::needs(const Option& other) { return o_->needs(other.o_), *this; }
std::size_t Option::count() const { return o_->count(); }

struct Command::Impl {
  CLI::App app;
  Impl(const std::string& name, const std::string& description) : app(description, name) {}
};

Command::Command(const std::string& name, const std::string& description)
    : impl_(std::make_unique<Impl>(name, description)) {
  configure(impl_->app);
}
Command::~Command() = default;

Option Command::option(const std::string& name, std::string& into, const std::string& help) {
  return Option(impl_->app.add_option(name, into, help));
}
Option Command::option(const std::string& name, int& into, const std::string& help) {
  return Option(impl_->app.add_option(name, into, help));
}
Option Command::option(const std::string& name, double& into, const std::string& help) {
  return Option(impl_->app.add_option(name, into, help));
}
Option Command::option(const std::string& name, std::vector<std::string>& into, const std::string& help) {
  return Option(impl_->app.add_option(name, into, help));
}
Option Command::flag(const std::string& name, bool& into, const std::string& help) {
  return Option(impl_->app.add_flag(name, into, help));
}
void Command::footer(const std::string& text) { impl_->app.footer(text); }

int Command::parse(int argc, const char* const* argv) { return five_models::cli::parse(impl_->app, argc, argv); }
int Command::usage_error(const std::string& message) const {
  return five_models::cli::usage_error(impl_->app, message);
}
std::vector<std::string> Command::given() const {
  std::vector<std::string> out;
  for (const CLI::Option* o : impl_->app.get_options())
    if (o->count() > 0) out.push_back(o->get_name());
  return out;
}

}  // namespace five_models::cli
