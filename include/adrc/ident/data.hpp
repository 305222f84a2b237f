// Measured data for identification: experiments of (t, u, y) read from CSV.
// A file is a header naming the columns, then one row of numbers per sample;
// several experiments come as several files or as an `experiment` column
// (rows of one experiment need not be adjacent; experiments keep the order
// they first appear in). Sampling may be non-uniform; time must increase
// within an experiment. Every fault is a DataError naming the file, the line
// (1-based) and the column, the value and what was expected.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace adrc::ident {

struct DataColumns {
  std::string time = "t";
  std::string input;   // empty: the only column left besides time, output, experiment... (see read_data_csv)
  std::string output;  // empty: as for input
  std::string experiment = "experiment";  // optional; absent column: one experiment per file
};

struct Experiment {
  std::string name;    // "<file>" or "<file>[<experiment value>]"
  std::string source;  // the file
  std::string input_name, output_name;
  std::vector<double> t, u, y;
  std::vector<int> line;  // the file's line of each sample (1-based)
};

// The experiments of one CSV text. Without --input/--output the header must
// hold exactly two columns besides time and experiment: the first is the
// input, the second the output (the order "t, inputs, outputs"). Fields are
// separated by commas; spaces around a field and a trailing '\r' are ignored;
// blank lines and lines starting with '#' are skipped; a header name may be
// quoted ("u").
std::vector<Experiment> read_data_csv(std::string_view text, const std::string& source, const DataColumns& columns);

// The file's experiments (a DataError if it cannot be read).
std::vector<Experiment> load_data_csv(const std::string& path, const DataColumns& columns);

}  // namespace adrc::ident
