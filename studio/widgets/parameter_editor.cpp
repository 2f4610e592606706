#include "widgets/parameter_editor.h"

#include <QCheckBox>
#include <QCoreApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>

#include "widgets/units.h"
#include "widgets/wheel_guard.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <limits>

namespace mrc::studio {
namespace {

// The labels the registration parameters' names give (parameterLabel), listed for lupdate: each is
// shown through tr(). A parameter added later shows its English label until it is listed here.
[[maybe_unused]] constexpr const char* kParameterLabels[] = {
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Crop radius"),
    // The importers' read options (Properties > Import options).
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Up"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Units"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Axes"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Unity axes"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Density cell"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Density min points"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Tau"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Min opacity"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Mesh surface samples"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Density"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Voxel"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Normal radius"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Fpfh radius"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Mutual"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Min mutual matches"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "One way when unreliable"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Ratio"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Max keypoints"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Max correspondences"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Noise bound"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Max clique time"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Estimate scale"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Min inliers"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Compatibility"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Pivots"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Inlier threshold"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Iterations"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Inlier distance"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Min sample distance"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Seed"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Max correspondence"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Voxel resolution"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Covariance neighbours"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Max iterations"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Fine voxel"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Fitness distance"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Shift search"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Max profile shift"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Try turns"),
    QT_TRANSLATE_NOOP("mrc::studio::ParameterEditor", "Min fitness")};

// Unit suffixes the names carry; they go into the editor, not the label.
constexpr const char* kUnitSuffixes[] = {"_m", "_deg", "_s", "_px", "_mm", "_cm"};

QString defaultText(const plugin::ParameterSpec& spec) {
    QString text = QString::fromStdString(plugin::formatParameterValue(spec.default_value));
    if (!spec.unit.empty()) text += " " + QString::fromStdString(spec.unit);
    return text;
}

int decimalsFor(const plugin::ParameterSpec& spec) {
    // Enough digits for the default and the minimum (e.g. 1e-6 cost thresholds).
    double smallest = std::abs(std::get<double>(spec.default_value));
    if (spec.minimum && *spec.minimum > 0) smallest = std::min(smallest > 0 ? smallest : *spec.minimum, *spec.minimum);
    if (!(smallest > 0)) return 3;
    return std::clamp(static_cast<int>(std::ceil(-std::log10(smallest))) + 2, 4, 9);  // at least 4: τ and shares
}

// The heading of a group of dotted names ("source.tau" is in "source").
QString groupTitle(const std::string& group) {
    if (group == "source") return ParameterEditor::tr("Source filters (the reconstruction)");
    if (group == "target") return ParameterEditor::tr("Target filters (the scan)");
    if (group == "features") return ParameterEditor::tr("Features and matching");
    if (group == "tls") return QStringLiteral("TLS-clique");
    if (group == "turbo") return QStringLiteral("TurboClique");
    if (group == "ransac") return QStringLiteral("RANSAC");
    if (group == "fgr") return QStringLiteral("FGR");
    if (group == "fine") return ParameterEditor::tr("Fine stage");
    if (group == "constraint") return ParameterEditor::tr("Verdict: the search for a better place");
    if (group == "turns") return ParameterEditor::tr("Verdict: turned placements");
    if (group.empty()) return ParameterEditor::tr("Sampling and verdict");
    QString title = QString::fromStdString(group);
    title[0] = title[0].toUpper();
    return title;
}

std::string groupOf(const std::string& name) {
    const auto dot = name.find('.');
    return dot == std::string::npos ? std::string() : name.substr(0, dot);
}

}  // namespace

QString parameterLabel(const plugin::ParameterSpec& spec) {
    std::string name = spec.name;
    if (const auto dot = name.rfind('.'); dot != std::string::npos) name = name.substr(dot + 1);
    for (const char* suffix : kUnitSuffixes) {
        const std::string s(suffix);
        if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0) {
            name.resize(name.size() - s.size());
            break;
        }
    }
    if (name == "enabled") return ParameterEditor::tr("Use these filters");  // under its group's heading
    QString label = QString::fromStdString(name).replace('_', ' ');
    if (!label.isEmpty()) label[0] = label[0].toUpper();
    return ParameterEditor::tr(label.toUtf8().constData());
}

ParameterEditor::ParameterEditor(QWidget* parent) : QWidget(parent) {
    form_ = new QFormLayout(this);
    form_->setContentsMargins(0, 0, 0, 0);
}

void ParameterEditor::setParameters(const std::vector<plugin::ParameterSpec>& specs, const plugin::ParameterValues& values) {
    while (form_->rowCount() > 0) form_->removeRow(0);
    specs_ = specs;
    editors_.clear();
    // Headings where the dotted names change group, once any name has a group.
    const bool grouped = std::any_of(specs_.begin(), specs_.end(), [](const auto& s) { return !groupOf(s.name).empty(); });
    std::string group = "\x01";  // none yet
    for (const plugin::ParameterSpec& spec : specs_) {
        if (grouped && groupOf(spec.name) != group) {
            group = groupOf(spec.name);
            auto* heading = new QLabel("<b>" + groupTitle(group).toHtmlEscaped() + "</b>", this);
            heading->setContentsMargins(0, form_->rowCount() ? 8 : 0, 0, 0);
            form_->addRow(heading);
        }
        const plugin::ParameterValue value = values.has(spec.name) ? values.all().at(spec.name) : spec.default_value;
        QWidget* editor = nullptr;
        const QString unit = spec.unit.empty() ? QString() : unitSuffix(spec.unit.c_str());
        switch (spec.type) {
        case plugin::ParameterType::Bool: {
            auto* box = new QCheckBox(this);
            box->setChecked(std::get<bool>(value));
            connect(box, &QCheckBox::toggled, this, &ParameterEditor::changed);
            editor = box;
            break;
        }
        case plugin::ParameterType::Int: {
            auto* spin = new QSpinBox(this);
            spin->setRange(spec.minimum ? static_cast<int>(*spec.minimum) : 0,
                           spec.maximum ? static_cast<int>(std::min(*spec.maximum, 2e9)) : std::numeric_limits<int>::max());
            spin->setValue(static_cast<int>(std::get<std::int64_t>(value)));
            spin->setSuffix(unit);
            connect(spin, &QSpinBox::valueChanged, this, &ParameterEditor::changed);
            editor = spin;
            break;
        }
        case plugin::ParameterType::Double: {
            auto* spin = new QDoubleSpinBox(this);
            spin->setDecimals(decimalsFor(spec));
            spin->setRange(spec.minimum ? *spec.minimum : -1e9, spec.maximum ? *spec.maximum : 1e9);
            const double v = std::get<double>(value);
            spin->setSingleStep(v != 0 ? std::pow(10.0, std::floor(std::log10(std::abs(v)))) / 2 : 0.1);
            spin->setValue(v);
            spin->setSuffix(unit);
            // A -1 default that means "decide for me" (τ = the median): say so instead of showing -1.
            if (spec.minimum && *spec.minimum == -1.0 && std::get<double>(spec.default_value) == -1.0)
                spin->setSpecialValueText(tr("auto"));
            connect(spin, &QDoubleSpinBox::valueChanged, this, &ParameterEditor::changed);
            editor = spin;
            break;
        }
        case plugin::ParameterType::String: {
            auto* line = new QLineEdit(QString::fromStdString(std::get<std::string>(value)), this);
            connect(line, &QLineEdit::editingFinished, this, &ParameterEditor::changed);
            editor = line;
            break;
        }
        case plugin::ParameterType::Choice: {
            auto* combo = new QComboBox(this);
            for (const std::string& choice : spec.choices) combo->addItem(QString::fromStdString(choice));
            combo->setCurrentText(QString::fromStdString(std::get<std::string>(value)));
            connect(combo, &QComboBox::currentIndexChanged, this, &ParameterEditor::changed);
            editor = combo;
            break;
        }
        }
        editor->setObjectName(QString::fromStdString(spec.name));
        // The registration parameters' descriptions are translated (the engine marks them with
        // mrc::translatable); a plugin's own are shown as it words them.
        editor->setToolTip(tr("%1\nDefault: %2").arg(QCoreApplication::translate("PipelineParameters", spec.description.c_str()), defaultText(spec)));
        form_->addRow(parameterLabel(spec), editor);
        editors_.push_back(editor);
    }
    guardWheel(this);
}

plugin::ParameterValue ParameterEditor::valueOf(std::size_t i) const {
    QWidget* editor = editors_[i];
    switch (specs_[i].type) {
    case plugin::ParameterType::Bool: return static_cast<QCheckBox*>(editor)->isChecked();
    case plugin::ParameterType::Int: return static_cast<std::int64_t>(static_cast<QSpinBox*>(editor)->value());
    case plugin::ParameterType::Double: return static_cast<QDoubleSpinBox*>(editor)->value();
    case plugin::ParameterType::String: return static_cast<QLineEdit*>(editor)->text().toStdString();
    case plugin::ParameterType::Choice: return static_cast<QComboBox*>(editor)->currentText().toStdString();
    }
    return {};
}

plugin::ParameterValues ParameterEditor::values() const {
    plugin::ParameterValues out;
    for (std::size_t i = 0; i < specs_.size(); ++i) out.set(specs_[i].name, valueOf(i));
    return out;
}

plugin::ParameterValues ParameterEditor::changedValues() const {
    plugin::ParameterValues out;
    for (std::size_t i = 0; i < specs_.size(); ++i) {
        const plugin::ParameterValue v = valueOf(i);
        bool same = v == specs_[i].default_value;
        // Spin boxes round to their decimals: compare doubles at that precision.
        if (const auto* d = std::get_if<double>(&v))
            same = std::abs(*d - std::get<double>(specs_[i].default_value)) <=
                   0.5 * std::pow(10.0, -static_cast<QDoubleSpinBox*>(editors_[i])->decimals());
        if (!same) out.set(specs_[i].name, v);
    }
    return out;
}

void ParameterEditor::setValue(const std::string& name, const plugin::ParameterValue& value) {
    // By the parameter's own type, the value converted to it: a value of another alternative (an
    // integer for a switch, say) must not be cast to the wrong widget. A text for a number is
    // ignored.
    const auto number = [&]() -> std::optional<double> {
        if (const auto* b = std::get_if<bool>(&value)) return *b ? 1.0 : 0.0;
        if (const auto* n = std::get_if<std::int64_t>(&value)) return static_cast<double>(*n);
        if (const auto* d = std::get_if<double>(&value)) return *d;
        return std::nullopt;
    };
    const auto text = [&] {
        if (const auto* t = std::get_if<std::string>(&value)) return QString::fromStdString(*t);
        return QString::fromStdString(plugin::formatParameterValue(value));
    };
    for (std::size_t i = 0; i < specs_.size(); ++i) {
        if (specs_[i].name != name) continue;
        QWidget* editor = editors_[i];
        switch (specs_[i].type) {
            case plugin::ParameterType::Bool:
                if (const auto v = number()) static_cast<QCheckBox*>(editor)->setChecked(*v != 0.0);
                break;
            case plugin::ParameterType::Int:
                if (const auto v = number()) static_cast<QSpinBox*>(editor)->setValue(static_cast<int>(std::lround(*v)));
                break;
            case plugin::ParameterType::Double:
                if (const auto v = number()) static_cast<QDoubleSpinBox*>(editor)->setValue(*v);
                break;
            case plugin::ParameterType::Choice: static_cast<QComboBox*>(editor)->setCurrentText(text()); break;
            case plugin::ParameterType::String: static_cast<QLineEdit*>(editor)->setText(text()); break;
        }
    }
}

QWidget* ParameterEditor::editorFor(const std::string& name) const {
    for (std::size_t i = 0; i < specs_.size(); ++i)
        if (specs_[i].name == name) return editors_[i];
    return nullptr;
}

}  // namespace mrc::studio
