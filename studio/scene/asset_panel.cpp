#include "scene/asset_panel.h"

#include "widgets/parameter_editor.h"
#include "widgets/units.h"
#include "widgets/wheel_guard.h"

#include "mrc/io/world_import.h"
#include "mrc/plugin/registry.h"

#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFontDatabase>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>

#include <cmath>

namespace mrc::studio {

AssetPanel::AssetPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    appearance_box_ = new QGroupBox(this);
    auto* form = new QFormLayout(appearance_box_);
    colours_label_ = new QLabel(this);
    auto* colour_row = new QHBoxLayout;
    colours_ = new QComboBox(this);
    colours_->addItems({QString(), QString()});
    colour_button_ = new QPushButton(this);
    colour_button_->setFixedWidth(40);
    colour_row->addWidget(colours_, 1);
    colour_row->addWidget(colour_button_);
    form->addRow(colours_label_, colour_row);
    point_size_label_ = new QLabel(this);
    point_size_ = new QDoubleSpinBox(this);
    point_size_->setRange(1.0, 20.0);
    form->addRow(point_size_label_, point_size_);
    opacity_label_ = new QLabel(this);
    opacity_ = new QSlider(Qt::Horizontal, this);
    opacity_->setRange(0, 100);
    form->addRow(opacity_label_, opacity_);
    layout->addWidget(appearance_box_);

    import_box_ = new QGroupBox(this);
    auto* import_layout = new QVBoxLayout(import_box_);
    import_editor_ = new ParameterEditor(this);
    reload_ = new QPushButton(this);
    import_layout->addWidget(import_editor_);
    import_layout->addWidget(reload_, 0, Qt::AlignRight);
    layout->addWidget(import_box_);

    facts_ = new QPlainTextEdit(this);
    facts_->setReadOnly(true);
    facts_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    layout->addWidget(facts_, 1);

    connect(colours_, &QComboBox::currentIndexChanged, this, [this](int index) {
        appearance_.single_colour = index == 1;
        emit appearanceChanged(appearance_);
    });
    connect(colour_button_, &QPushButton::clicked, this, [this] {
        const auto& c = appearance_.colour;
        const QColor chosen = QColorDialog::getColor(QColor::fromRgbF(c[0], c[1], c[2]), this, tr("Colour of the asset"));
        if (!chosen.isValid()) return;
        appearance_.colour = {static_cast<float>(chosen.redF()), static_cast<float>(chosen.greenF()), static_cast<float>(chosen.blueF())};
        appearance_.single_colour = true;
        showAppearance();
        emit appearanceChanged(appearance_);
    });
    connect(point_size_, &QDoubleSpinBox::valueChanged, this, [this](double size) {
        appearance_.point_size_px = static_cast<float>(size);
        emit appearanceChanged(appearance_);
    });
    connect(opacity_, &QSlider::valueChanged, this, [this](int percent) {
        appearance_.opacity = static_cast<float>(percent) / 100.0f;
        emit appearanceChanged(appearance_);
    });
    connect(reload_, &QPushButton::clicked, this, [this] { emit reloadRequested(import_editor_->changedValues()); });
    retranslate();
    setAsset(nullptr);
    guardWheel(this);
}

void AssetPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(event);
}

void AssetPanel::retranslate() {
    appearance_box_->setTitle(tr("Appearance"));
    colours_label_->setText(tr("Colours"));
    colours_->setItemText(0, tr("Own colours"));
    colours_->setItemText(1, tr("Single colour"));
    colour_button_->setToolTip(tr("Choose the single colour"));
    point_size_label_->setText(tr("Point size"));
    point_size_->setSuffix(unitSuffix("px"));
    opacity_label_->setText(tr("Opacity"));
    import_box_->setTitle(tr("Import options"));
    reload_->setText(tr("Reload with these options"));
    facts_->setPlaceholderText(tr("Select an asset in the scene to see its properties."));
}

void AssetPanel::setAsset(const StudioAsset* asset) {
    appearance_box_->setEnabled(asset != nullptr);
    if (!asset) {
        facts_->clear();
        import_box_->hide();
        return;
    }
    facts_->setPlainText(tr("File: %1\nFormat: %2\n\n%3").arg(asset->path, asset->format, asset->description));
    appearance_ = asset->appearance;
    point_size_->setEnabled(asset->isPointCloud());
    showAppearance();
    const auto importer = plugin::Registry::global().importer(asset->format.toStdString());
    auto specs = importer ? importer->parameters() : std::vector<plugin::ParameterSpec>{};
    specs.insert(specs.begin(), io::upAxisParameterSpec());  // every format: which way is up
    import_editor_->setParameters(specs, asset->import_options);
    import_box_->show();
}

void AssetPanel::setAppearance(const AssetAppearance& appearance) {
    appearance_ = appearance;
    showAppearance();
    emit appearanceChanged(appearance_);
}

void AssetPanel::showAppearance() {
    const QSignalBlocker b1(colours_), b2(point_size_), b3(opacity_);  // showing is not changing
    colours_->setCurrentIndex(appearance_.single_colour ? 1 : 0);
    point_size_->setValue(appearance_.point_size_px);
    opacity_->setValue(static_cast<int>(std::lround(appearance_.opacity * 100.0f)));
    updateColourButton();
}

void AssetPanel::updateColourButton() {
    const auto& c = appearance_.colour;
    colour_button_->setStyleSheet(QStringLiteral("background-color: %1").arg(QColor::fromRgbF(c[0], c[1], c[2]).name()));
}

QString AssetPanel::factsText() const { return facts_->toPlainText(); }

}  // namespace mrc::studio
