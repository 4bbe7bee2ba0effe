#include "observe/plot_scripts.h"

#include <sstream>

#include "base/output_files.h"
#include "base/subprocess.h"
#include "observe/series_row.h"

namespace porebox {

namespace {

const char* kPreamble =
    "set datafile separator ','\n"
    "set datafile columnheaders\n"
    "set grid lc rgb '#dddddd'\n"
    "set key top right font ',10'\n"
    "set xlabel 'axial strain (%)'\n"
    "set xrange [0:*]\nset autoscale xfixmax\n";

// A series column in gnuplot, named by its field list: column('axial_strain').
std::string col(double SeriesRow::*field) { return "column('" + series_column(field) + "')"; }

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string curves_script(const std::string& title, int first_cell_column, int cells) {
  std::ostringstream s;
  s << "# porebox: the curves of this test, from series.csv. Restyle freely and run `gnuplot plots.gp`.\n"
    << "set terminal pngcairo noenhanced size 1400,1500 font ',11'\n"
    << "set output 'curves.png'\n"
    << kPreamble << "d = 'series.csv'\n"
    << "set multiplot layout 3,2 title " << quoted(title) << " font ',14'\n"
    << "set ylabel 'void ratio e'\n"
    << "plot d using (100*" << col(&SeriesRow::axial_strain) << "):(" << col(&SeriesRow::void_ratio) << ") with lines lw 2 title 'e'\n"
    << "set ylabel 'deviator sigma1 - sigma3 (kPa)'\n"
    << "plot d using (100*" << col(&SeriesRow::axial_strain) << "):(" << col(&SeriesRow::deviator) << "/1e3) with lines lw 2 title 'q'\n"
    << "set ylabel 'pore pressure u (kPa)'\n"
    << "plot ";
  if (cells > 0)
    s << "for [k=0:" << cells - 1 << "] d using (100*" << col(&SeriesRow::axial_strain) << "):(column(" << first_cell_column
      << "+k)/1e3) with lines lw 1 lc rgb '#bbbbbb' title (k == 0 ? 'cells' : ''), ";
  s << "d using (100*" << col(&SeriesRow::axial_strain) << "):(" << col(&SeriesRow::pore_pressure) << "/1e3) with lines lw 2 lc rgb '#c03020' "
       "title 'mean u'\n"
    << "set ylabel \"sin(phi')\"\n"
    << "plot d using (100*" << col(&SeriesRow::axial_strain) << "):(" << col(&SeriesRow::sin_phi) << ") with lines lw 2 title \"sin(phi')\"\n"
    << "set ylabel 'contacts'\n"
    << "plot d using (100*" << col(&SeriesRow::axial_strain) << "):(" << col(&SeriesRow::contacts) << ") with lines lw 2 title 'contacts'\n"
    << "set ylabel 'anisotropy'\n"
    << "plot d using (100*" << col(&SeriesRow::axial_strain) << "):(" << col(&SeriesRow::fabric_anisotropy) << ") with lines lw 2 title 'contact "
       "orientations a', "
       "d using (100*" << col(&SeriesRow::axial_strain) << "):(" << col(&SeriesRow::force_anisotropy) << ") with lines lw 2 title 'normal forces "
       "a_f'\n"
    << "unset multiplot\n";
  return s.str();
}

std::string cyclic_script(const std::string& title, int first_ru_column, int cells) {
  std::ostringstream s;
  s << "# porebox: the curves of this cyclic test, from series.csv. Restyle freely and run `gnuplot plots.gp`.\n"
    << "set terminal pngcairo noenhanced size 1400,1500 font ',11'\n"
    << "set output 'curves.png'\n"
    << "set datafile separator ','\nset datafile columnheaders\nset grid lc rgb '#dddddd'\nset key top right font ',10'\n"
    << "d = 'series.csv'\n"
    << "set multiplot layout 3,2 title " << quoted(title) << " font ',14'\n"
    << "set xlabel \"mean effective stress p' (kPa)\"\nset ylabel 'deviator q (kPa)'\n"
    << "plot d using (" << col(&SeriesRow::mean_effective_stress) << "/1e3):(" << col(&SeriesRow::deviator) << "/1e3) with lines lw 1 title "
       "'effective stress path'\n"
    << "set xlabel 'axial strain (%)'\nset ylabel 'deviator q (kPa)'\n"
    << "plot d using (100*" << col(&SeriesRow::axial_strain) << "):(" << col(&SeriesRow::deviator) << "/1e3) with lines lw 1 title 'q'\n"
    << "set xlabel 'cycles'\nset ylabel 'excess pore-pressure ratio ru'\nplot ";
  if (cells > 0)
    s << "for [k=0:" << cells - 1 << "] d using (" << col(&SeriesRow::cycles) << "):(column(" << first_ru_column
      << "+k)) with lines lw 1 lc rgb '#bbbbbb' title (k == 0 ? 'cells' : ''), ";
  s << "d using (" << col(&SeriesRow::cycles) << "):(" << col(&SeriesRow::ru) << ") with lines lw 2 lc rgb '#c03020' title 'mean ru'\n"
    << "set ylabel 'axial strain (%)'\n"
    << "plot d using (" << col(&SeriesRow::cycles) << "):(100*" << col(&SeriesRow::axial_strain) << ") with lines lw 1 title 'axial strain', "
       "d using (" << col(&SeriesRow::cycles) << "):(100*" << col(&SeriesRow::double_amplitude_strain) << ") with lines lw 2 title 'double amplitude "
       "(this cycle)'\n"
    << "set ylabel 'deviator q (kPa)'\n"
    << "plot d using (" << col(&SeriesRow::cycles) << "):(" << col(&SeriesRow::deviator) << "/1e3) with lines lw 1 title 'q', "
       "d using (" << col(&SeriesRow::cycles) << "):(" << col(&SeriesRow::deviator_target) << "/1e3) with lines lw 1 dt 2 title 'q target'\n"
    << "set ylabel 'coordination number'\n"
    << "plot d using (" << col(&SeriesRow::cycles) << "):(" << col(&SeriesRow::coordination_number) << ") with lines lw 2 title 'contacts per grain'\n"
    << "unset multiplot\n";
  return s.str();
}

std::string compare_script(const std::string& title, const std::string& png, const std::vector<CompareSeries>& ss) {
  std::ostringstream s;
  s << "# porebox: tests compared, from their series.csv. Restyle freely and run gnuplot on this file.\n"
    << "set terminal pngcairo noenhanced size 1400,1000 font ',11'\n"
    << "set output " << quoted(png) << "\n"
    << kPreamble << "set multiplot layout 2,2 title " << quoted(title) << " font ',14'\n";
  // A panel of one column (scaled); a series with a band shades mean +- the column "<name>_sd".
  auto panel = [&](const std::string& ylabel, double SeriesRow::*column, const std::string& scale) {
    s << "set ylabel " << quoted(ylabel) << "\nplot ";
    const std::string y = col(column) + scale, sd = "column('" + series_column(column) + "_sd')" + scale;
    bool first = true;
    for (std::size_t i = 0; i < ss.size(); ++i) {
      if (!ss[i].band) continue;
      s << (first ? "" : ", \\\n     ") << quoted(ss[i].csv) << " using (100*" << col(&SeriesRow::axial_strain) << "):(" << y << " - "
        << sd << "):(" << y << " + " << sd << ") with filledcurves lc " << i + 1
        << " fs transparent solid 0.2 noborder notitle";
      first = false;
    }
    for (std::size_t i = 0; i < ss.size(); ++i) {
      s << (first ? "" : ", \\\n     ") << quoted(ss[i].csv) << " using (100*" << col(&SeriesRow::axial_strain) << "):(" << y
        << ") with lines lc " << i + 1 << " lw 2 title " << quoted(ss[i].label);
      first = false;
    }
    s << "\n";
  };
  panel("void ratio e", &SeriesRow::void_ratio, "");
  panel("deviator (kPa)", &SeriesRow::deviator, "/1e3");
  panel("pore pressure (kPa)", &SeriesRow::pore_pressure, "/1e3");
  panel("sin(phi')", &SeriesRow::sin_phi, "");
  s << "unset multiplot\n";
  return s.str();
}

std::string write_and_plot(const std::string& dir, const std::string& name, const std::string& script) {
  write_file_atomic(dir + "/" + name, script);
  if (!on_path("gnuplot"))
    return "gnuplot not found: " + dir + "/" + name + " is written; to make its PNG, apt-get install gnuplot-nox, "
           "then cd " + dir + " && gnuplot " + name;
  const int code = wait_child(spawn({"gnuplot", name}, dir, dir + "/gnuplot.log"));
  if (code != 0) return "gnuplot failed on " + dir + "/" + name + " (exit " + std::to_string(code) + "; see gnuplot.log)";
  return "";
}

}  // namespace porebox
