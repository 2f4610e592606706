// Two small charts of the selected result: the fine stage's convergence (cost and inliers per
// iteration) and the residual histogram with the 1, 2 and 5 cm marks.
#pragma once

#include "mrc/registration/fine.h"

#include <QWidget>

#include <cstdint>
#include <vector>

namespace mrc::studio {

class ConvergencePlot : public QWidget {
    Q_OBJECT
public:
    explicit ConvergencePlot(QWidget* parent = nullptr);
    void setHistory(const std::vector<FineIteration>& history);
    QSize sizeHint() const override { return {260, 120}; }
    std::size_t iterations() const { return history_.size(); }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    std::vector<FineIteration> history_;
};

class ResidualHistogram : public QWidget {
    Q_OBJECT
public:
    explicit ResidualHistogram(QWidget* parent = nullptr);
    void setDistances(const std::vector<float>& distance_m, double range_m);
    QSize sizeHint() const override { return {260, 110}; }
    const std::vector<std::uint32_t>& bins() const { return bins_; }
    double rangeM() const { return range_m_; }  // the range drawn: at least the one asked, wide enough for 95 % of the data

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    std::vector<std::uint32_t> bins_;
    double range_m_ = 0.1;
};

}  // namespace mrc::studio
