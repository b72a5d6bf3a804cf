#include "cli/parse_errors.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <optional>

#include "core/config/names.hpp"
#include "scenarios/key_index.hpp"

namespace rlx::cli {
namespace {

// The app and the subcommands parsed below it, outermost first.
std::vector<const CLI::App*> parsed_chain(const CLI::App& app) {
  std::vector<const CLI::App*> chain{&app};
  while (!chain.back()->get_subcommands().empty())
    chain.push_back(chain.back()->get_subcommands().front());
  return chain;
}

std::string command_line(const std::vector<const CLI::App*>& chain) {
  std::string s = "rlx";
  for (std::size_t i = 1; i < chain.size(); ++i) s += " " + chain[i]->get_name();
  return s;
}

std::vector<std::string> subcommand_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const auto* s : app.get_subcommands([](const CLI::App*) { return true; }))
    names.push_back(s->get_name());
  return names;
}

bool is_option_token(const std::string& t) {
  if (t.size() < 2 || t[0] != '-') return false;
  return !(std::isdigit(static_cast<unsigned char>(t[1])) || t[1] == '.');  // -1, -.5
}

const CLI::Option* find_option(const std::vector<const CLI::App*>& chain, const std::string& name) {
  for (const auto* a : chain)
    if (const auto* o = a->get_option_no_throw(name)) return o;
  return nullptr;
}

std::vector<std::string> option_names(const std::vector<const CLI::App*>& chain) {
  std::vector<std::string> names;
  for (const auto* a : chain)
    for (const auto* o : a->get_options()) {
      for (const auto& l : o->get_lnames()) names.push_back("--" + l);
      for (const auto& s : o->get_snames()) names.push_back("-" + s);
    }
  return names;
}

// `--steps 1000` (or --steps=1000): the option and its value as written.
struct Unknown {
  std::string name, value;
};

std::optional<Unknown> first_unknown_option(const std::vector<const CLI::App*>& chain,
                                            const std::vector<std::string>& args) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& t = args[i];
    if (t == "--") break;
    if (!is_option_token(t)) continue;
    const auto eq = t.find('=');
    Unknown u{t.substr(0, eq), eq == std::string::npos ? "" : t.substr(eq + 1)};
    if (find_option(chain, u.name)) continue;
    if (eq == std::string::npos && i + 1 < args.size() && !is_option_token(args[i + 1]))
      u.value = args[i + 1];
    return u;
  }
  return std::nullopt;
}

std::string unknown_option(const std::vector<const CLI::App*>& chain, const Unknown& u) {
  const std::string cmd = command_line(chain);
  const std::string near = did_you_mean(u.name, option_names(chain));
  if (find_option(chain, "--set")) {
    std::string leaf = u.name.substr(u.name.find_first_not_of('-'));
    std::replace(leaf.begin(), leaf.end(), '-', '_');
    const auto keys = scenario_keys_ending_in(leaf);
    if (!keys.empty()) {
      const std::string value = u.value.empty() ? "VALUE" : u.value;
      std::string also;
      for (std::size_t k = 1; k < keys.size(); ++k) also += ", --set " + keys[k] + "=" + value;
      return fmt::format("{}: unknown option {}{}; scenario keys are set with --set: --set {}={}{}",
                         cmd, u.name, near, keys.front(), value,
                         also.empty() ? "" : " (or" + also + ")");
    }
  }
  return fmt::format("{}: unknown option {}{}; see `{} --help` for its options", cmd, u.name, near,
                     cmd);
}

std::string unknown_command(const CLI::App& app, const std::string& name) {
  const auto names = subcommand_names(app);
  return fmt::format("rlx: unknown command '{}'{}; expected one of {}", name,
                     did_you_mean(name, names), join_names(names));
}

// The first argument that is neither an option nor an option's value: a command's name.
std::optional<std::string> first_word(const CLI::App& app, const std::vector<std::string>& args) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (!is_option_token(args[i])) return args[i];
    const auto* o = app.get_option_no_throw(args[i].substr(0, args[i].find('=')));
    if (o && o->get_type_size() > 0 && args[i].find('=') == std::string::npos) ++i;  // its value
  }
  return std::nullopt;
}

std::string extras(const std::vector<const CLI::App*>& chain, const CLI::ParseError& e,
                   const std::vector<std::string>& args) {
  if (const auto u = first_unknown_option(chain, args)) return unknown_option(chain, *u);
  if (chain.size() == 1)
    if (const auto w = first_word(*chain.front(), args)) return unknown_command(*chain.front(), *w);
  // Positional extras: CLI11 lists them last first; name them in the order written.
  const std::string text = e.what();
  std::vector<std::string> listed;
  for (const auto& a : args)
    if (text.find(" " + a) != std::string::npos && a != chain.back()->get_name())
      listed.push_back(a);
  const std::string cmd = command_line(chain);
  return fmt::format("{}: unexpected argument{} {}; see `{} --help` for what it takes", cmd,
                     listed.size() == 1 ? "" : "s", fmt::join(listed, " "), cmd);
}

std::string required(const std::vector<const CLI::App*>& chain, const CLI::ParseError& e,
                     const std::vector<std::string>& args) {
  const CLI::App& last = *chain.back();
  const std::string cmd = command_line(chain);
  if (chain.size() == 1) {
    if (const auto w = first_word(last, args)) return unknown_command(last, *w);
    return fmt::format("rlx: name a command, one of {}; see `rlx --help`",
                       join_names(subcommand_names(last)));
  }
  if (last.get_require_subcommand_min() > 0 && last.get_subcommands().empty())
    return fmt::format("{}: name one of {}; see `{} --help`", cmd,
                       join_names(subcommand_names(last)), cmd);
  for (const auto* o : last.get_options())
    if (o->get_required() && o->count() == 0) {
      if (o->get_positional())
        return fmt::format("{}: missing {} ({}); see `{} --help`", cmd, o->get_name(),
                           o->get_description(), cmd);
      return fmt::format("{}: missing required option {} ({}); see `{} --help`", cmd, o->get_name(),
                         o->get_description(), cmd);
    }
  return fmt::format("{}: {}; see `{} --help`", cmd, e.what(), cmd);
}

// "Could not convert: --episodes = 1e3" -> "--episodes 1e3: expected a whole number".
std::string conversion(const std::vector<const CLI::App*>& chain, const std::string& text) {
  const std::string cmd = command_line(chain);
  const std::string head = "Could not convert: ";
  const auto eq = text.find(" = ");
  if (text.rfind(head, 0) != 0 || eq == std::string::npos) return fmt::format("{}: {}", cmd, text);
  const std::string name = text.substr(head.size(), eq - head.size());
  const std::string value = text.substr(eq + 3);
  const auto* o = find_option(chain, name);
  const std::string type = o ? o->get_type_name() : "";
  const char* expected = type == "INT" || type == "UINT" ? "a whole number"
                         : type == "FLOAT"               ? "a number"
                                                         : "a value of its type";
  return fmt::format("{}: {} {}: expected {}", cmd, name, value, expected);
}

std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

}  // namespace

std::string describe_parse_error(const CLI::App& app, const CLI::ParseError& e,
                                 const std::vector<std::string>& args) {
  const auto chain = parsed_chain(app);
  const std::string cmd = command_line(chain);
  if (dynamic_cast<const CLI::ExtrasError*>(&e)) return one_line(extras(chain, e, args));
  if (dynamic_cast<const CLI::RequiredError*>(&e)) return one_line(required(chain, e, args));
  if (dynamic_cast<const CLI::ConversionError*>(&e)) return one_line(conversion(chain, e.what()));
  std::string text = e.what();
  if (dynamic_cast<const CLI::ValidationError*>(&e)) {
    // "what: unknown category ...": a positional's name adds nothing to its message.
    const auto colon = text.find(": ");
    if (colon != std::string::npos && !is_option_token(text.substr(0, colon)))
      text = text.substr(colon + 2);
    return one_line(fmt::format("{}: {}", cmd, text));
  }
  return one_line(fmt::format("{}: {}; see `{} --help`", cmd, text, cmd));
}

}  // namespace rlx::cli
