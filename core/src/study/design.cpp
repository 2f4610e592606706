#include "mrc/study/design.h"

#include "mrc/util/error.h"

#include <algorithm>

namespace mrc::study {

namespace {

void checkCount(int n) {
    if (n < 1 || n > 26) throw ParameterError("a study design needs 1 to 26 conditions, not " + std::to_string(n));
}

}  // namespace

Design designFromName(const std::string& name) {
    if (name == "latin") return Design::Latin;
    if (name == "williams") return Design::Williams;
    throw ParameterError("unknown study design '" + name + "' (latin or williams)");
}

std::string designName(Design design) { return design == Design::Latin ? "latin" : "williams"; }

std::vector<Order> latinSquare(int n) {
    checkCount(n);
    std::vector<Order> rows(n, Order(n));
    for (int r = 0; r < n; ++r)
        for (int k = 0; k < n; ++k) rows[r][k] = (r + k) % n;
    return rows;
}

std::vector<Order> williamsSequences(int n) {
    checkCount(n);
    // Base row 0, 1, n-1, 2, n-2, ...: alternately the next from the bottom and from the top.
    Order base = {0};
    for (int k = 1, low = 1, high = n - 1; k < n; ++k) base.push_back(k % 2 == 1 ? low++ : high--);
    const int count = n % 2 == 0 ? n : 2 * n;
    std::vector<Order> rows;
    for (int p = 0; p < count; ++p) {
        Order row(n);
        for (int k = 0; k < n; ++k) row[k] = (base[k] + p) % n;
        if (n % 2 == 1 && p % 2 == 1) std::reverse(row.begin(), row.end());
        rows.push_back(row);
    }
    return rows;
}

std::vector<Order> sequences(Design design, int n) { return design == Design::Latin ? latinSquare(n) : williamsSequences(n); }

Order conditionOrder(Design design, int n, int participant) {
    if (participant < 0) throw ParameterError("participant index must be 0 or more");
    const auto rows = sequences(design, n);
    return rows[static_cast<std::size_t>(participant) % rows.size()];
}

Order roomOrder(int rooms, int participant) {
    if (rooms < 1) throw ParameterError("a study needs at least one room");
    Order order(rooms);
    for (int k = 0; k < rooms; ++k) order[k] = (participant + k) % rooms;
    return order;
}

bool Balance::positions_balanced() const {
    if (position_counts.empty()) return true;
    const int first = position_counts[0][0];
    for (const auto& row : position_counts)
        for (int c : row)
            if (c != first) return false;
    return true;
}

bool Balance::carryover_balanced() const {
    int expected = -1;
    for (std::size_t a = 0; a < carryover_counts.size(); ++a)
        for (std::size_t b = 0; b < carryover_counts.size(); ++b) {
            if (a == b) continue;
            if (expected < 0) expected = carryover_counts[a][b];
            if (carryover_counts[a][b] != expected) return false;
        }
    return true;
}

Balance balanceOf(const std::vector<Order>& orders, int n) {
    Balance balance;
    balance.position_counts.assign(n, std::vector<int>(n, 0));
    balance.carryover_counts.assign(n, std::vector<int>(n, 0));
    for (const Order& order : orders) {
        if (static_cast<int>(order.size()) != n) throw ParameterError("an order of the wrong length");
        for (int k = 0; k < n; ++k) {
            if (order[k] < 0 || order[k] >= n) throw ParameterError("an order names a condition that is not there");
            ++balance.position_counts[order[k]][k];
            if (k > 0) ++balance.carryover_counts[order[k - 1]][order[k]];
        }
    }
    return balance;
}

std::string letters(const Order& order) {
    std::string text;
    for (int c : order) text.push_back(static_cast<char>('A' + c));
    return text;
}

}  // namespace mrc::study
