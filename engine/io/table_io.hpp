#pragma once
/// \file table_io.hpp
/// Time tables as CSV (`time,x,v`) and OpenSim storage files (`.sto`), written at full
/// precision (shortest text that reads back to the same double) and read back for guesses.
///
/// `.sto` layout written (OpenSim 4 compatible):
/// ```
/// <name>
/// version=1
/// nRows=<rows>
/// nColumns=<columns including time>
/// inDegrees=no
/// endheader
/// time<TAB>x<TAB>v ...
/// 0<TAB>0<TAB>0 ...
/// ```
#include <Eigen/Dense>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "engine/io/trajectory.hpp"

namespace dynopt {

/// Columns of numbers; column 0 is time (s).
struct Table {
  std::vector<std::string> columns;
  Eigen::MatrixXd data;  ///< rows x columns
  int rows() const { return static_cast<int>(data.rows()); }
};

/// Shortest round-trip text of a double ("nan", "inf", "-inf" for non-finite values).
std::string formatValue(double v);

void writeCsv(std::ostream& os, const Table& t);
void writeSto(std::ostream& os, const Table& t, const std::string& name);

/// Reads a CSV (comma, tab or space separated; `#` comment lines skipped) or `.sto` file
/// (detected by its `endheader` line). The first column must be `time`, strictly increasing.
/// Errors are InputError "FILE:LINE:COL: what".
Table readTable(const std::filesystem::path& file);

/// Tables of a trajectory: states and controls, each with the time column.
Table stateTable(const Trajectory& tr);
Table controlTable(const Trajectory& tr);
/// States and controls side by side (for .sto).
Table fullTable(const Trajectory& tr);

/// A trajectory from tables: columns named like `state_names` become states, like
/// `control_names` controls (other columns are ignored). Each table's time column is its
/// own; the result uses the time of the first table, interpolating the others onto it.
Trajectory trajectoryFromTables(const std::vector<Table>& tables,
                                const std::vector<std::string>& state_names,
                                const std::vector<std::string>& control_names,
                                int* matched_columns = nullptr);

}  // namespace dynopt
