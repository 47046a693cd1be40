// `formsim generate swarm|platoon|v`: scenario files for many robots (issue 12), written by the
// same code users run, so the shipped platoon and V scenarios are reproducible from the command
// in their first line.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

namespace formsim::cli {

struct GenerateOptions {
  std::string kind;                   ///< swarm, platoon or v
  std::size_t robots = 0;             ///< robots in the scenario, >= 1
  std::size_t laser_beams = 0;        ///< swarm: beams of each robot's laser; 0 = no laser
  std::size_t laser_every = 1;        ///< swarm: physics ticks between two scans
  double laser_range = 4.0;           ///< swarm: the laser's range_max, m
  std::string controller = "wander";  ///< swarm: wander or giovanni
  double spacing = 0.0;               ///< m between neighbours; 0 = the kind's default
  double dx = 1.0, dy = 1.0;          ///< v: the offset of each wing robot to the one before it, m
  double duration = 0.0;              ///< s; 0 = the kind's default
  std::uint64_t seed = 1;             ///< the scenario's run seed
};

/// The scenario text for `o`, its first line the command that writes it (without -o).
/// Throws CLI::ValidationError naming the flag for values the layout cannot take.
std::string generateScenario(const GenerateOptions& o);

/// Registers `generate` with its subcommands swarm, platoon and v.
void addGenerateCommand(CLI::App& app);

}  // namespace formsim::cli
