// A form built from a component's self-describing parameters (plugin::ParameterSpec): one editor
// per parameter with its unit, range and a tooltip that says what it does and its default. Used for
// importer options (reload with other axes) and the registration panel's settings.
#pragma once

#include "mrc/plugin/parameters.h"

#include <QWidget>

#include <vector>

class QFormLayout;

namespace mrc::studio {

class ParameterEditor : public QWidget {
    Q_OBJECT
public:
    explicit ParameterEditor(QWidget* parent = nullptr);

    // Replaces the form; `values` overrides the specs' defaults where set.
    void setParameters(const std::vector<plugin::ParameterSpec>& specs, const plugin::ParameterValues& values = {});
    // Only what differs from the defaults, so a saved set stays small and follows new defaults.
    plugin::ParameterValues changedValues() const;
    plugin::ParameterValues values() const;  // every parameter
    void setValue(const std::string& name, const plugin::ParameterValue& value);
    const std::vector<plugin::ParameterSpec>& specs() const { return specs_; }
    QWidget* editorFor(const std::string& name) const;

signals:
    void changed();

private:
    plugin::ParameterValue valueOf(std::size_t i) const;

    QFormLayout* form_ = nullptr;
    std::vector<plugin::ParameterSpec> specs_;
    std::vector<QWidget*> editors_;
};

// "noise_bound_m" -> "Noise bound", the unit going into the editor's suffix.
QString parameterLabel(const plugin::ParameterSpec& spec);

}  // namespace mrc::studio
