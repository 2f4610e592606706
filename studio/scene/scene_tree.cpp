#include "scene/scene_tree.h"

#include <QAction>
#include <QFileInfo>
#include <QHeaderView>
#include <QKeyEvent>
#include <QMenu>

namespace mrc::studio {
namespace {
constexpr int kIndexRole = Qt::UserRole + 1;
}

SceneTree::SceneTree(QWidget* parent) : QTreeWidget(parent) {
    setColumnCount(2);
    header()->setSectionResizeMode(0, QHeaderView::Stretch);
    header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    reconstructions_ = new QTreeWidgetItem(this);
    scans_ = new QTreeWidgetItem(this);
    for (QTreeWidgetItem* group : {reconstructions_, scans_}) {
        group->setFlags(Qt::ItemIsEnabled);
        group->setExpanded(true);
    }
    connect(this, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* item, int column) {
        const QVariant index = item->data(0, kIndexRole);
        if (column == 0 && index.isValid()) emit visibilityChanged(index.toInt(), item->checkState(0) == Qt::Checked);
    });
    connect(this, &QTreeWidget::itemSelectionChanged, this, [this] { emit assetSelected(selectedAsset()); });
    // Two files of one name ("pcl-office1_keypoints.pcd", "pcl-office2_keypoints.pcd") differ at
    // their ends: elide in the middle; the tooltip has the whole path.
    setTextElideMode(Qt::ElideMiddle);
    remove_action_ = new QAction(this);
    setContextMenuPolicy(Qt::CustomContextMenu);
    connect(this, &QWidget::customContextMenuRequested, this, [this](const QPoint& at) {
        QTreeWidgetItem* item = itemAt(at);
        if (!item || !item->data(0, kIndexRole).isValid()) return;
        const int index = item->data(0, kIndexRole).toInt();
        QMenu menu(this);
        menu.addAction(remove_action_);
        if (menu.exec(viewport()->mapToGlobal(at)) == remove_action_)
            QMetaObject::invokeMethod(this, [this, index] { emit removeRequested(index); }, Qt::QueuedConnection);
    });
    retranslate();
}

void SceneTree::retranslate() {
    setHeaderLabels({tr("Asset"), tr("Elements")});
    reconstructions_->setText(0, tr("Reconstructions"));
    scans_->setText(0, tr("Scans"));
    remove_action_->setText(tr("Remove from the scene"));
}

void SceneTree::keyPressEvent(QKeyEvent* event) {
    if ((event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) && selectedAsset() >= 0) {
        // After the key event: the removal rebuilds the tree, which must not happen inside its own handler.
        QMetaObject::invokeMethod(this, [this, index = selectedAsset()] { emit removeRequested(index); }, Qt::QueuedConnection);
        event->accept();
        return;
    }
    QTreeWidget::keyPressEvent(event);
}

void SceneTree::clearAssets() {
    const QSignalBlocker block(this);
    for (QTreeWidgetItem* group : {reconstructions_, scans_}) qDeleteAll(group->takeChildren());
}

void SceneTree::selectAsset(int index) {
    if (QTreeWidgetItem* item = itemOf(index)) setCurrentItem(item);
    else clearSelection();
}

std::size_t SceneTree::elementsOf(const StudioAsset& asset) {
    if (const auto* splats = std::get_if<GaussianCloud>(asset.data.get())) return splats->size();
    if (const auto* points = std::get_if<PointCloud>(asset.data.get())) return points->size();
    return std::get<TriangleMesh>(*asset.data).faceCount();
}

QTreeWidgetItem* SceneTree::itemOf(int index) const {
    for (QTreeWidgetItem* group : {reconstructions_, scans_})
        for (int i = 0; i < group->childCount(); ++i)
            if (group->child(i)->data(0, kIndexRole).toInt() == index) return group->child(i);
    return nullptr;
}

void SceneTree::updateAsset(int index, const StudioAsset& asset) {
    if (QTreeWidgetItem* item = itemOf(index)) {
        const QSignalBlocker block(this);
        item->setText(1, QLocale().toString(static_cast<qulonglong>(elementsOf(asset))));
    }
}

void SceneTree::setAssetVisible(int index, bool visible) {
    if (QTreeWidgetItem* item = itemOf(index)) {
        const QSignalBlocker block(this);
        item->setCheckState(0, visible ? Qt::Checked : Qt::Unchecked);
    }
}

void SceneTree::addAsset(int index, const StudioAsset& asset) {
    const std::size_t elements = elementsOf(asset);
    QTreeWidgetItem* item = nullptr;
    {
        const QSignalBlocker block(this);  // building the item is no user's visibility change
        item = new QTreeWidgetItem(asset.isReconstruction() ? reconstructions_ : scans_);
        item->setText(0, QFileInfo(asset.path).fileName());
        item->setToolTip(0, asset.path);
        item->setText(1, QLocale().toString(static_cast<qulonglong>(elements)));
        item->setData(0, kIndexRole, index);
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable);
        item->setCheckState(0, Qt::Checked);
    }
    setCurrentItem(item);
}

int SceneTree::selectedAsset() const {
    const auto items = selectedItems();
    if (items.isEmpty()) return -1;
    const QVariant index = items.first()->data(0, kIndexRole);
    return index.isValid() ? index.toInt() : -1;
}

}  // namespace mrc::studio
