// The Properties dock: for the selected asset, its appearance (own or single colour, point size,
// opacity), its import options with a Reload button (e.g. the SPZ axis convention), and the facts
// core reports about the file (counts, bounds, SH degree, anisotropy statistics).
#pragma once

#include "scene/studio_asset.h"

#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QPlainTextEdit;
class QPushButton;
class QSlider;

namespace mrc::studio {

class ParameterEditor;

class AssetPanel : public QWidget {
    Q_OBJECT
public:
    explicit AssetPanel(QWidget* parent = nullptr);

    void setAsset(const StudioAsset* asset);  // null: nothing selected
    QString factsText() const;
    AssetAppearance appearance() const { return appearance_; }
    void setAppearance(const AssetAppearance& appearance);  // as the user would, emits appearanceChanged
    ParameterEditor* importOptions() const { return import_editor_; }
    QPushButton* reloadButton() const { return reload_; }

signals:
    void appearanceChanged(const mrc::studio::AssetAppearance& appearance);
    void reloadRequested(const mrc::plugin::ParameterValues& options);

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    void showAppearance();
    void updateColourButton();

    AssetAppearance appearance_;
    QGroupBox* appearance_box_ = nullptr;
    QLabel* colours_label_ = nullptr;
    QComboBox* colours_ = nullptr;
    QPushButton* colour_button_ = nullptr;
    QLabel* point_size_label_ = nullptr;
    QDoubleSpinBox* point_size_ = nullptr;
    QLabel* opacity_label_ = nullptr;
    QSlider* opacity_ = nullptr;
    QGroupBox* import_box_ = nullptr;
    ParameterEditor* import_editor_ = nullptr;
    QPushButton* reload_ = nullptr;
    QPlainTextEdit* facts_ = nullptr;
};

}  // namespace mrc::studio
