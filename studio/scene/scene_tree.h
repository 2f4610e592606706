// The scene tree dock: assets grouped as Reconstructions (splats, meshes) and Scans (point
// clouds), each with a visibility check box; selecting one shows its properties.
#pragma once

#include "scene/studio_asset.h"

#include <QTreeWidget>

#include <vector>

namespace mrc::studio {

class SceneTree : public QTreeWidget {
    Q_OBJECT
public:
    explicit SceneTree(QWidget* parent = nullptr);
    void addAsset(int index, const StudioAsset& asset);  // `index` into the window's asset list
    int selectedAsset() const;                           // -1 when none
    void retranslate();

signals:
    void visibilityChanged(int index, bool visible);
    void assetSelected(int index);

private:
    QTreeWidgetItem* reconstructions_ = nullptr;
    QTreeWidgetItem* scans_ = nullptr;
};

}  // namespace mrc::studio
