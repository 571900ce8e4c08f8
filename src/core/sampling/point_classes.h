#pragma once
// Multi-capacity sampling (paper Section 3.3): points come in classes, class
// k's points get capacities proportional to its ratio theta_k, and each class
// holds a share of the points.
#include <string>
#include <vector>

namespace ccbn {

struct PointClasses {
    std::vector<double> ratios;  ///< theta_k, one per class
    std::vector<double> shares;  ///< share of the points per class (normalized)
};

/// The classes of ratios and shares as given (either may be empty): shares
/// default to equal, need ratios, and come one per class.
/// \throw InputError naming `shares_option`.
PointClasses point_classes(std::vector<double> ratios, std::vector<double> shares, const std::string& shares_option);

/// Parses "1:2[:...]" into positive numbers. \throw InputError naming `option`.
std::vector<double> parse_ratio_list(const std::string& text, const std::string& option);

/// Class of each of n points: exactly n, class k gets round(n * share_k)
/// points (largest remainders), in class order.
std::vector<int> assign_classes(int n, const std::vector<double>& shares);

}  // namespace ccbn
