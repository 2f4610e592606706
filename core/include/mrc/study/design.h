// Presentation orders for a within-subjects study: which condition a participant sees first,
// second, ... (indices 0..n-1 into the plan's conditions), and in which order the rooms come.
//  - Latin square (the paper's): the cyclic square, row r = (r, r+1, ..., r+n-1) mod n. Within
//    each group of n participants every condition comes once in each position.
//  - Williams design (Williams 1949; the generator of Bradley 1958): base row 0, 1, n-1, 2, n-2, ...;
//    participant p gets (base + p) mod n, reversed when p is odd and n is odd. n sequences for
//    even n, 2n for odd n; balanced for first-order carry-over (every ordered pair of conditions
//    follows directly the same number of times) as well as for position.
#pragma once

#include <string>
#include <vector>

namespace mrc::study {

using Order = std::vector<int>;  // condition indices, in presentation order

enum class Design { Latin, Williams };
Design designFromName(const std::string& name);  // "latin" | "williams"; throws ParameterError
std::string designName(Design design);

std::vector<Order> latinSquare(int conditions);         // n rows; conditions in 1..26
std::vector<Order> williamsSequences(int conditions);   // n rows (n even) or 2n (n odd)
std::vector<Order> sequences(Design design, int conditions);
// Participant p (0-based, in recruitment order) takes sequence p mod count; the plan says how
// many participants complete the design (a multiple of the count).
Order conditionOrder(Design design, int conditions, int participant);
// Rooms counterbalanced the same way: participant p sees room (p + k) mod rooms at position k.
Order roomOrder(int rooms, int participant);

// How balanced a set of sequences is: how often each condition comes at each position, and how
// often each ordered pair (a directly followed by b) occurs; equal counts = balanced.
struct Balance {
    std::vector<std::vector<int>> position_counts;  // [condition][position]
    std::vector<std::vector<int>> carryover_counts; // [first][then]
    bool positions_balanced() const;
    bool carryover_balanced() const;  // over every ordered pair of distinct conditions
};
Balance balanceOf(const std::vector<Order>& orders, int conditions);

// "ABECD" for {0, 1, 4, 2, 3}.
std::string letters(const Order& order);

}  // namespace mrc::study
