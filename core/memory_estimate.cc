#include "core/memory_estimate.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace slopelab::core {

namespace {

double section_area(const Section& section) {
  double area = 0.0;
  for (const LayerPolygon& polygon : section.polygons()) area += polygon.area;
  return area;
}

std::string gigabytes(double bytes) {
  std::ostringstream text;
  text.precision(3);
  text << bytes / 1e9 << " GB";
  return text.str();
}

}  // namespace

MemoryEstimate sph_memory_estimate(const Case& study_case) {
  const SphSettings& sph = *study_case.sph;
  const Section& section = study_case.section;
  const double width = section.x_max() - section.x_min();
  double top = section.base();
  for (const Point& vertex : section.surface().vertices()) top = std::max(top, vertex.y);
  const double height = top - section.base();
  const double dx = sph.dx;
  const double soil = section_area(section) / (dx * dx);
  const double boundary = 3.0 * (width + 2.0 * height) / dx;
  MemoryEstimate estimate{"SPH", "sph.dx", sph.source_line, soil + boundary, "particles", 0.0};
  estimate.bytes = process_base_bytes + estimate.count * sph_bytes_per_particle;
  return estimate;
}

MemoryEstimate fe_mechanics_memory_estimate(const Case& study_case, const FemSolverSettings& settings, int line,
                                            const std::string& table) {
  const double h = settings.mesh_size;
  const double cells = section_area(study_case.section) / (h * h);
  const double nodes = cells * settings.degree * settings.degree;
  MemoryEstimate estimate{"FE mechanics", table + ".mesh_size", line, 2.0 * nodes, "degrees of freedom", 0.0};
  estimate.bytes = process_base_bytes + estimate.count * fe_mechanics_bytes_per_dof;
  return estimate;
}

MemoryEstimate fe_seepage_memory_estimate(const Case& study_case) {
  const SeepageSettings& seepage = *study_case.seepage;
  const double h = seepage.surface_mesh_size > 0.0 ? std::min(seepage.mesh_size, seepage.surface_mesh_size)
                                                   : seepage.mesh_size;
  const double cells = section_area(study_case.section) / (h * h);
  const double nodes = cells * seepage.degree * seepage.degree;
  MemoryEstimate estimate{"FE seepage", seepage.surface_mesh_size > 0.0 ? "seepage.surface_mesh_size"
                                                                        : "seepage.mesh_size",
                          seepage.source_line, nodes, "degrees of freedom", 0.0};
  estimate.bytes = process_base_bytes + estimate.count * fe_seepage_bytes_per_dof;
  return estimate;
}

std::vector<MemoryEstimate> memory_estimates(const Case& study_case, const std::string& command,
                                             const std::string& solver) {
  std::vector<MemoryEstimate> estimates;
  const bool study = command == "study" && study_case.study;
  const bool sph = study_case.sph && (command == "runout" || solver == "sph" || study);
  if (sph) estimates.push_back(sph_memory_estimate(study_case));
  if (study_case.srm && ((solver == "fem" && command == "srm") || study))
    estimates.push_back(fe_mechanics_memory_estimate(study_case, study_case.srm->fem, study_case.srm->source_line,
                                                     "srm.fem"));
  if (solver == "fem" && command == "footing" && study_case.footing)
    estimates.push_back(fe_mechanics_memory_estimate(study_case, study_case.footing->fem,
                                                     study_case.footing->source_line, "footing.fem"));
  const bool seepage_water = study_case.water.source == WaterSettings::Source::seepage;
  if (study_case.seepage && (command == "seepage" || study || seepage_water))
    estimates.push_back(fe_seepage_memory_estimate(study_case));
  return estimates;
}

double machine_memory_bytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string name;
  double kilobytes = 0.0;
  while (meminfo >> name >> kilobytes) {
    if (name == "MemTotal:") return kilobytes * 1024.0;
    meminfo.ignore(256, '\n');
  }
  return static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

void refuse_beyond_memory(const Case& study_case, const std::vector<MemoryEstimate>& estimates,
                          double machine_bytes, double fraction) {
  std::vector<std::string> messages;
  for (const MemoryEstimate& estimate : estimates) {
    if (estimate.bytes <= fraction * machine_bytes) continue;
    std::ostringstream message;
    message.precision(3);
    message << study_case.path << ":" << std::max(1, estimate.line) << ":1: " << estimate.key << ": the "
            << estimate.analysis << " model would have about " << estimate.count << " " << estimate.counted
            << " and need about " << gigabytes(estimate.bytes) << " of memory; this machine has "
            << gigabytes(machine_bytes) << " (a run may use at most " << std::lround(100.0 * fraction)
            << " % of it, " << gigabytes(fraction * machine_bytes) << "). A coarser " << estimate.key
            << " needs less: the count grows with the inverse square of it.";
    messages.push_back(message.str());
  }
  if (!messages.empty()) throw CaseError(messages);
}

}  // namespace slopelab::core
