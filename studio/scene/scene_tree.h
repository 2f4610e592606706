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
    void updateAsset(int index, const StudioAsset& asset);  // after a reload: new counts
    void setAssetVisible(int index, bool visible);         // the check box, without a visibilityChanged
    int selectedAsset() const;                           // -1 when none
    void selectAsset(int index);
    void clearAssets();                                  // the groups stay
    void retranslate();

signals:
    void visibilityChanged(int index, bool visible);
    void assetSelected(int index);
    void removeRequested(int index);  // the context menu's Remove, or the Delete key

protected:
    void keyPressEvent(QKeyEvent* event) override;

private:
    QTreeWidgetItem* itemOf(int index) const;
    static std::size_t elementsOf(const StudioAsset& asset);
    QTreeWidgetItem* reconstructions_ = nullptr;
    QTreeWidgetItem* scans_ = nullptr;
    QAction* remove_action_ = nullptr;
};

}  // namespace mrc::studio
