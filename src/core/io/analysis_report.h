#pragma once
// The measures of a point set as JSON (in every report) and its spectrum
// curves as CSV.
#include <nlohmann/json.hpp>
#include <ostream>

#include "analysis/point_set_analysis.h"

namespace ccbn {

/// Capacity, valence, spacing and (if computed) the radial power and
/// anisotropy curves; not the spectrum image.
nlohmann::json analysis_json(const PointSetAnalysis& analysis);

/// The paper's valence classes: shares of 4 or less, 5, 6, 7, 8 or more.
nlohmann::json valence_shares_json(const ValenceHistogram& histogram);

/// "frequency,radial_power" and "frequency,anisotropy_db" CSV files.
void write_radial_power_csv(const Spectrum& spectrum, std::ostream& out);
void write_anisotropy_csv(const Spectrum& spectrum, std::ostream& out);

}  // namespace ccbn
