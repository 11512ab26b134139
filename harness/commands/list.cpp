// mps list: kernels, variants, tunings and what this CPU runs, as text, JSON or names.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>

#include "harness/commands/command.hpp"
#include "harness/context.hpp"
#include "variants/common/hwy_targets.hpp"
#include "variants/registry.hpp"

namespace mps::commands {

namespace {

using nlohmann::json;

struct ListArgs {
  bool json = false, untested = false;
  std::string names;  // "", "available" or "simd"
};

std::string joined_names(const json& names) {
  std::string out;
  for (const auto& n : names) out += " " + n.get<std::string>();
  return out;
}

// One line: what this CPU cannot run, and why (the end of make test).
void print_untested(const json& catalogue) {
  std::map<std::string, std::string> by_reason;  // reason -> variants
  for (const auto& v : catalogue["variants"])
    if (!v["available"].get<bool>())
      (by_reason[v["reason"].get<std::string>()] += " ") += v["name"].get<std::string>();
  std::string line;
  // Highway targets compiled in that this CPU (or MPS_FORCE_NO_AVX512) does not run.
  std::string targets;
  const auto runnable = runnable_hwy_targets();
  for (const HwyTarget& t : compiled_hwy_targets())
    if (std::none_of(runnable.begin(), runnable.end(),
                     [&](const HwyTarget& r) { return r.bit == t.bit; }))
      targets += " " + t.name;
  if (!targets.empty()) line = "Highway targets" + targets + " (not run by this CPU)";
  if (catalogue.contains("not_built")) {  // not compiled for this processor at all
    const json& not_built = catalogue["not_built"];
    line += (line.empty() ? "" : "; ") + joined_names(not_built["folders"]).substr(1) + " (" +
            not_built["reason"].get<std::string>() + ")";
  }
  if (by_reason.empty() && line.empty()) {
    std::printf("Not tested on this CPU: nothing (every variant and Highway target ran here).\n");
    return;
  }
  for (const auto& [reason, names] : by_reason)
    line += (line.empty() ? "" : "; ") + names.substr(1) + " (" + reason + ")";
  std::printf("Not tested on this CPU: %s.\n", line.c_str());
}

void print_variant(const json& v) {
  std::printf("%-20s %-8s %-7s %-9s %-6s %s\n", v["name"].get<std::string>().c_str(),
              v["layout"].get<std::string>().c_str(), v["parallelism"].get<std::string>().c_str(),
              v["isa"].get<std::string>().c_str(), v["precision"].get<std::string>().c_str(),
              v["available"].get<bool>()
                  ? "available"
                  : ("UNAVAILABLE: " + v["reason"].get<std::string>()).c_str());
  std::printf("    %s\n", v["description"].get<std::string>().c_str());
  const std::string family = v["family"].get<std::string>();
  std::printf("    family: %s (docs/variants/%s.md)\n", family.c_str(), family.c_str());
  std::printf("    tunings:%s (default %s)\n", joined_names(v["tunings"]).c_str(),
              v["default_tuning"].get<std::string>().c_str());
  if (v.contains("targets"))
    std::printf("    Highway target: %s (this CPU runs:%s; --isa or MPS_ISA picks another)\n",
                v["target"].get<std::string>().c_str(), joined_names(v["targets"]).c_str());
  for (const auto& [k, how] : v["kernels"].items())
    if (how != "own" && how != "none")  // "none": a phase this variant has no such work for
      std::printf("    %-18s %s\n", k.c_str(), how.get<std::string>().c_str());
}

int list_command(const ListArgs& a) {
  const json j = catalogue_json();
  if (a.untested) {
    print_untested(j);
    return kOk;
  }
  if (!a.names.empty()) {  // one name a line, for scripts
    for (const auto& v : j["variants"])
      if (v["available"].get<bool>() && (a.names == "available" || v["isa"] != "scalar"))
        std::printf("%s\n", v["name"].get<std::string>().c_str());
    return kOk;
  }
  if (a.json) {
    std::cout << j.dump(2) << "\n";
    return kOk;
  }
  std::printf("kernels (in step order):");
  for (const auto& k : kKernels) std::printf(" %s", std::string(k.name).c_str());
  std::printf("\n\n");
  for (const auto& v : j["variants"]) print_variant(v);
  if (j.contains("not_built"))
    std::printf("\n%s:%s\n", j["not_built"]["reason"].get<std::string>().c_str(),
                joined_names(j["not_built"]["folders"]).c_str());
  return kOk;
}

}  // namespace

Command add_list(CLI::App& app) {
  auto a = std::make_shared<ListArgs>();
  auto* sub = app.add_subcommand("list", "kernels, variants, tunings, availability");
  sub->add_flag("--json", a->json, "print JSON");
  sub->add_option("--names", a->names,
                  "only the names of the variants this CPU can run: available or simd")
      ->check(CLI::IsMember({"available", "simd"}));
  sub->add_flag("--untested", a->untested, "one line: what this CPU cannot run, and why");
  return {sub, [a] { return list_command(*a); }};
}

}  // namespace mps::commands
