// A histogram of log10 ρ (anisotropy, min σ / max σ) over [1e-7, 1] with the median and the
// current τ marked: what the τ slider cuts away.
#pragma once

#include <QWidget>

#include <vector>

namespace mrc::studio {

class RhoHistogram : public QWidget {
    Q_OBJECT
public:
    explicit RhoHistogram(QWidget* parent = nullptr);
    void setValues(const std::vector<float>& sorted_rho);  // ascending, as AnisotropyIndex keeps them
    void setTau(double tau);
    QSize sizeHint() const override { return {260, 110}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    std::vector<int> bins_;
    double median_log_ = 0.0, tau_log_ = 0.0;
};

}  // namespace mrc::studio
