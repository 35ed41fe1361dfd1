#include "chladni/study_sections.hpp"

#include "drive/drive_section.hpp"
#include "sweep/sweep_section.hpp"

namespace chladni {

void register_study_sections(ScenarioSections& sections) {
  sections.add("drive",
               [](YamlReader& reader, const YAML::Node& node,
                  const SectionContext&) -> std::optional<std::any> {
                 if (auto spec = read_drive_section(reader, node))
                   return std::any(std::move(*spec));
                 return std::nullopt;
               });
  sections.add("sweep",
               [](YamlReader& reader, const YAML::Node& node,
                  const SectionContext& context) -> std::optional<std::any> {
                 auto spec = read_sweep_section(reader, node);
                 if (!spec) return std::nullopt;
                 // The axes must name declared parameters: checked here, where both are known.
                 check_sweep_parameters(*spec, context.parameter_names, context.diagnostics);
                 return std::any(std::move(*spec));
               });
}

const ScenarioSections& study_sections() {
  static const ScenarioSections sections = [] {
    ScenarioSections s;
    register_study_sections(s);
    return s;
  }();
  return sections;
}

LoadOptions with_study_sections(LoadOptions options) {
  options.sections = &study_sections();
  return options;
}

const DriveSpec* drive_section(const Scenario& scenario) {
  return scenario.section<DriveSpec>("drive");
}

const SweepSpec* sweep_section(const Scenario& scenario) {
  return scenario.section<SweepSpec>("sweep");
}

}  // namespace chladni
