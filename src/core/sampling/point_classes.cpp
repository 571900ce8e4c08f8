#include "sampling/point_classes.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "util/errors.h"
#include "util/parse_number.h"

namespace ccbn {

PointClasses point_classes(std::vector<double> ratios, std::vector<double> shares, const std::string& shares_option) {
    if (ratios.empty() && !shares.empty()) throw InputError(shares_option, "goes with the class ratios");
    if (shares.empty()) shares.assign(ratios.size(), 1.0);
    if (shares.size() != ratios.size()) throw InputError(shares_option, "needs one share per class");
    return {std::move(ratios), std::move(shares)};
}

std::vector<double> parse_ratio_list(const std::string& text, const std::string& option) {
    std::vector<double> values;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ':')) {
        const std::optional<double> v = parse_double(item);
        if (!v || *v <= 0)
            throw InputError(option, "expected positive numbers separated by ':', got '" + text + "'");
        values.push_back(*v);
    }
    if (values.empty()) throw InputError(option, "expected positive numbers separated by ':'");
    return values;
}

std::vector<int> assign_classes(int n, const std::vector<double>& shares) {
    const double total = std::accumulate(shares.begin(), shares.end(), 0.0);
    const int k = static_cast<int>(shares.size());
    std::vector<int> count(k);
    std::vector<std::pair<double, int>> remainder;
    int assigned = 0;
    for (int c = 0; c < k; ++c) {
        double exact = n * shares[c] / total;
        count[c] = static_cast<int>(std::floor(exact));
        assigned += count[c];
        remainder.emplace_back(exact - count[c], c);
    }
    std::stable_sort(remainder.begin(), remainder.end(), [](auto& a, auto& b) { return a.first > b.first; });
    for (int r = 0; assigned < n; ++r, ++assigned) ++count[remainder[r % k].second];
    std::vector<int> classes;
    for (int c = 0; c < k; ++c) classes.insert(classes.end(), count[c], c);
    return classes;
}

}  // namespace ccbn
