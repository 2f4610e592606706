#!/usr/bin/env python3
"""Fills the studio's .ts files from the phrase book below (run after `update_translations`).

Translations live here, reviewed in one place, so that a new string added to the sources shows up
as missing in tests/gui's translation check until it is translated here too."""
import re
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

# source text -> (German, Simplified Chinese). Plural forms: a tuple of forms per language.
PHRASES = {
    "MR-Compare Studio": ("MR-Compare Studio", "MR-Compare Studio"),
    "&File": ("&Datei", "文件(&F)"),
    "&Open...": ("&Öffnen...", "打开(&O)..."),
    "&Quit": ("&Beenden", "退出(&Q)"),
    "&Help": ("&Hilfe", "帮助(&H)"),
    "&About MR-Compare Studio": ("Ü&ber MR-Compare Studio", "关于 MR-Compare Studio(&A)"),
    "Open a reconstruction or a scan (File > Open) to see what it holds.":
        ("Öffnen Sie eine Rekonstruktion oder einen Scan (Datei > Öffnen), um seinen Inhalt zu sehen.",
         "打开一个重建或扫描（文件 > 打开）以查看其内容。"),
    "Ready": ("Bereit", "就绪"),
    "Error: %1": ("Fehler: %1", "错误：%1"),
    "Opened %n file(s)": (("%n Datei geöffnet", "%n Dateien geöffnet"), ("已打开 %n 个文件",)),
    "Open reconstructions and scans": ("Rekonstruktionen und Scans öffnen", "打开重建和扫描"),
    "3D files (*.ply *.spz *.splat *.ksplat *.sog *.pcd *.xyz *.csv *.obj *.glb *.gltf *.fbx *.stl *.pts);;All files (*)":
        ("3D-Dateien (*.ply *.spz *.splat *.ksplat *.sog *.pcd *.xyz *.csv *.obj *.glb *.gltf *.fbx *.stl *.pts);;Alle Dateien (*)",
         "三维文件 (*.ply *.spz *.splat *.ksplat *.sog *.pcd *.xyz *.csv *.obj *.glb *.gltf *.fbx *.stl *.pts);;所有文件 (*)"),
    "Log": ("Protokoll", "日志"),
    "Filters": ("Filter", "过滤器"),
    "Scene": ("Szene", "场景"),
    "&Side by side (reconstructions | scans)": ("&Nebeneinander (Rekonstruktionen | Scans)", "并排显示（重建 | 扫描）(&S)"),
    "Properties": ("Eigenschaften", "属性"),
    "&View": ("&Ansicht", "视图(&V)"),
    "&Reset view": ("Ansicht &zurücksetzen", "重置视图(&R)"),
    "&Isometric": ("&Isometrisch", "等轴测(&I)"),
    "&Top": ("&Oben", "顶视图(&T)"),
    "&Front": ("&Vorne", "前视图(&F)"),
    "File: %1\nFormat: %2\n\n%3": ("Datei: %1\nFormat: %2\n\n%3", "文件：%1\n格式：%2\n\n%3"),
    "Asset": ("Objekt", "资源"),
    "Elements": ("Elemente", "元素数"),
    "Reconstructions": ("Rekonstruktionen", "重建"),
    "Scans": ("Scans", "扫描"),
    "%1: out of memory": ("%1: nicht genug Arbeitsspeicher", "%1：内存不足"),
    "Loading cancelled.": ("Laden abgebrochen.", "已取消加载。"),
    "Loading cancelled": ("Laden abgebrochen", "已取消加载"),
    "Open &Recent": ("&Zuletzt geöffnet", "最近打开(&R)"),
    "Cancel": ("Abbrechen", "取消"),
    "Still loading; try again when it is done": ("Es wird noch geladen; bitte danach erneut versuchen", "仍在加载中；请稍后再试"),
    "Loading %n file(s)...": (("Lade %n Datei...", "Lade %n Dateien..."), ("正在加载 %n 个文件...",)),
    "Source filters of the selected reconstruction": ("Quellfilter der ausgewählten Rekonstruktion", "所选重建的源过滤器"),
    "Radius crop": ("Radiuszuschnitt", "半径裁剪"),
    "Density (cell, min. splats)": ("Dichte (Zelle, min. Splats)", "密度（单元，最少高斯点数）"),
    "Minimum opacity": ("Mindestdeckkraft", "最小不透明度"),
    "Auto (median)": ("Automatisch (Median)", "自动（中位数）"),
    "Removed splats:": ("Entfernte Splats:", "被移除的高斯点："),
    "Hide": ("Ausblenden", "隐藏"),
    "Dim": ("Abblenden", "变暗"),
    "Show in red": ("Rot anzeigen", "以红色显示"),
    "Colour by anisotropy ρ": ("Nach Anisotropie ρ einfärben", "按各向异性 ρ 着色"),
    "Open a reconstruction to filter it.": ("Öffnen Sie eine Rekonstruktion, um sie zu filtern.", "打开一个重建以进行过滤。"),
    "Anisotropy threshold τ": ("Anisotropie-Schwelle τ", "各向异性阈值 τ"),
    "Anisotropy threshold τ = %1": ("Anisotropie-Schwelle τ = %1", "各向异性阈值 τ = %1"),
    "Anisotropy threshold τ = %1 (median)": ("Anisotropie-Schwelle τ = %1 (Median)", "各向异性阈值 τ = %1（中位数）"),
    "Kept %L1 of %L2 splats (%3 %), filtered in %4 ms":
        ("%L1 von %L2 Splats behalten (%3 %), gefiltert in %4 ms", "保留 %L2 个高斯点中的 %L1 个（%3 %），过滤用时 %4 毫秒"),
    "About MR-Compare Studio": ("Über MR-Compare Studio", "关于 MR-Compare Studio"),
    "MR-Compare Studio %1\nCompare 3D reconstructions with the room they came from.":
        ("MR-Compare Studio %1\nVergleichen Sie 3D-Rekonstruktionen mit dem Raum, aus dem sie stammen.",
         "MR-Compare Studio %1\n将三维重建与其来源的真实房间进行比较。"),
    "Colour of the asset": ("Farbe des Objekts", "资源颜色"),
    "Appearance": ("Darstellung", "外观"),
    "Colours": ("Farben", "颜色"),
    "Own colours": ("Eigene Farben", "自身颜色"),
    "Single colour": ("Einheitliche Farbe", "单一颜色"),
    "Choose the single colour": ("Einheitliche Farbe wählen", "选择单一颜色"),
    "Point size": ("Punktgröße", "点大小"),
    "Opacity": ("Deckkraft", "不透明度"),
    "Import options": ("Importoptionen", "导入选项"),
    "Reload with these options": ("Mit diesen Optionen neu laden", "使用这些选项重新加载"),
    "Select an asset in the scene to see its properties.": ("Wählen Sie ein Objekt in der Szene, um seine Eigenschaften zu sehen.", "在场景中选择一个资源以查看其属性。"),
    "Crop centre (m)": ("Zuschnittmitte (m)", "裁剪中心 (m)"),
    "Box region": ("Quaderbereich", "长方体区域"),
    "Fit to splats": ("An Splats anpassen", "适配到高斯点"),
    "Place the box around the splats, a tenth inside each side": ("Den Quader um die Splats legen, an jeder Seite ein Zehntel nach innen", "将长方体放在高斯点周围，每侧向内缩进十分之一"),
    "%L1 × %L2 × %L3 m": ("%L1 × %L2 × %L3 m", "%L1 × %L2 × %L3 米"),
    "Point (%1, %2, %3) m": ("Punkt (%1, %2, %3) m", "点 (%1, %2, %3) 米"),
    "Picked: %1": ("Ausgewählt: %1", "已拾取：%1"),
    "Reloading %1...": ("%1 wird neu geladen...", "正在重新加载 %1..."),
    "%1\nDefault: %2": ("%1\nStandard: %2", "%1\n默认值：%2"),
    'Double-click a point on the source, then the same point on the target; three or more pairs, spread out, fix the pose. View > Side by side shows the two apart.': ('Doppelklicken Sie einen Punkt auf der Quelle, dann denselben Punkt auf dem Ziel; drei oder mehr gut verteilte Paare legen die Lage fest. Ansicht > Nebeneinander zeigt beide getrennt.', '先双击源上的一个点，再双击目标上的同一点；三对或更多分散的点对即可确定位姿。视图 > 并排 可将两者分开显示。'),
    '#': ('Nr.', '序号'),
    'Source (m)': ('Quelle (m)', '源 (米)'),
    'Target (m)': ('Ziel (m)', '目标 (米)'),
    'Residual (cm)': ('Restfehler (cm)', '残差 (厘米)'),
    'With scale': ('Mit Maßstab', '含尺度'),
    'Solve a similarity (for reconstructions of unknown scale) instead of a rigid transform': ('Eine Ähnlichkeitstransformation (für Rekonstruktionen unbekannten Maßstabs) statt einer starren lösen', '求解相似变换（用于尺度未知的重建）而非刚体变换'),
    'Solve and apply': ('Lösen und anwenden', '求解并应用'),
    'Remove last': ('Letztes entfernen', '删除最后一个'),
    'Clear': ('Leeren', '清空'),
    'Nudge the source': ('Quelle verschieben', '微调源'),
    'Step': ('Schritt', '步长'),
    '(none)': ('(keines)', '（无）'),
    'Moves %1 onto %2 (as chosen in the Registration panel)': ('Bewegt %1 auf %2 (wie im Registrierungsbereich gewählt)', '将 %1 移到 %2 上（按配准面板中的选择）'),
    'Pick at least three pairs (%1 so far).': ('Wählen Sie mindestens drei Paare (bisher %1).', '请至少选取三对点（目前 %1 对）。'),
    'RMS of the pairs %L1 cm%2': ('RMS der Paare %L1 cm%2', '点对均方根误差 %L1 厘米%2'),
    ', scale %L1': (', Maßstab %L1', '，尺度 %L1'),
    'Cannot solve: %1': ('Nicht lösbar: %1', '无法求解：%1'),
    'Align by %n point pair(s)': ('Ausrichten an %n Punktpaar(en)', '按 %n 个点对对齐'),
    'Aligned by point pairs: %1': ('An Punktpaaren ausgerichtet: %1', '已按点对对齐：%1'),
    'Nudge': ('Verschieben', '微调'),
    'No fine stage': ('Keine Feinregistrierung', '无精配准阶段'),
    'cost %1 → %2': ('Kosten %1 → %2', '代价 %1 → %2'),
    'inliers (max %L1)': ('Inlier (max. %L1)', '内点（最多 %L1）'),
    '%n iteration(s)': ('%n Iteration(en)', '%n 次迭代'),
    'Registration %1 (%2): %3, fitness %L4 %, RMSE %L5 cm, %L6 s': ('Registrierung %1 (%2): %3, Fitness %L4 %, RMSE %L5 cm, %L6 s', '配准 %1（%2）：%3，吻合度 %L4 %，RMSE %L5 厘米，%L6 秒'),
    'valid': ('gültig', '有效'),
    'invalid': ('ungültig', '无效'),
    'Apply registration %1': ('Registrierung %1 anwenden', '应用配准 %1'),
    'Open a project': ('Projekt öffnen', '打开项目'),
    'MR-Compare projects (*.mrcproj)': ('MR-Compare-Projekte (*.mrcproj)', 'MR-Compare 项目 (*.mrcproj)'),
    'Save the project': ('Projekt speichern', '保存项目'),
    'Select the asset to place first': ('Wählen Sie zuerst das zu platzierende Objekt', '请先选择要放置的资源'),
    'Import a transform': ('Transformation importieren', '导入变换'),
    'Transforms (*.json *.txt);;All files (*)': ('Transformationen (*.json *.txt);;Alle Dateien (*)', '变换 (*.json *.txt);;所有文件 (*)'),
    '&Import transform for the selected asset...': ('Transformation für das gewählte Objekt &importieren...', '为所选资源导入变换(&I)...'),
    'Open &project...': ('&Projekt öffnen...', '打开项目(&P)...'),
    '&Save project': ('Projekt &speichern', '保存项目(&S)'),
    'Save project &as...': ('Projekt speichern &unter...', '项目另存为(&A)...'),
    '&Edit': ('&Bearbeiten', '编辑(&E)'),
    'Manual alignment': ('Manuelle Ausrichtung', '手动对齐'),
    'Registration': ('Registrierung', '配准'),
    'Import transform': ('Transformation importieren', '导入变换'),
    'Placed %1 by %2': ('%1 mit %2 platziert', '已按 %2 放置 %1'),
    'Writing the report...': ('Bericht wird geschrieben...', '正在生成报告...'),
    'Report: %1': ('Bericht: %1', '报告：%1'),
    'Report written: %1%2': ('Bericht geschrieben: %1%2', '报告已写入：%1%2'),
    'Write the report': ('Bericht schreiben', '生成报告'),
    'PDF (*.pdf)': ('PDF (*.pdf)', 'PDF 文件 (*.pdf)'),
    'Export the transform': ('Transformation exportieren', '导出变换'),
    'Registration result (*.json)': ('Registrierungsergebnis (*.json)', '配准结果 (*.json)'),
    "Also write the source moved into the scan's frame (PLY)?": ('Auch die in den Rahmen des Scans bewegte Quelle schreiben (PLY)?', '同时写出已移入扫描坐标系的源（PLY）？'),
    'Exported: %1': ('Exportiert: %1', '已导出：%1'),
    'Exported %n file(s)': ('%n Datei(en) exportiert', '已导出 %n 个文件'),
    'Untitled': ('Unbenannt', '未命名'),
    '%1%2 — MR-Compare Studio': ('%1%2 — MR-Compare Studio', '%1%2 — MR-Compare 工作室'),
    'Saved the project %1': ('Projekt %1 gespeichert', '项目 %1 已保存'),
    'Saved %1': ('%1 gespeichert', '已保存 %1'),
    'Error: a project opens into an empty window': ('Fehler: Ein Projekt öffnet sich nur in einem leeren Fenster', '错误：项目只能在空窗口中打开'),
    '%n asset(s) of the project could not be opened; its registrations are left out.': ('%n Objekt(e) des Projekts konnten nicht geöffnet werden; seine Registrierungen fehlen.', '项目中有 %n 个资源无法打开；其配准结果已略去。'),
    'Opened the project %1': ('Projekt %1 geöffnet', '已打开项目 %1'),
    'Autosave failed: %1': ('Automatisches Speichern fehlgeschlagen: %1', '自动保存失败：%1'),
    'Recovered the session autosaved in %1; save it as a project to keep it.': ('Die in %1 automatisch gespeicherte Sitzung wurde wiederhergestellt; speichern Sie sie als Projekt, um sie zu behalten.', '已恢复自动保存在 %1 的会话；请将其另存为项目以保留。'),
    'Filtering': ('Filtern', '过滤中'),
    'Downsampling': ('Ausdünnen', '降采样中'),
    'Computing features': ('Merkmale berechnen', '计算特征中'),
    'Matching': ('Zuordnen', '匹配中'),
    'Coarse alignment': ('Grobausrichtung', '粗配准'),
    'Fine alignment': ('Feinausrichtung', '精配准'),
    'Residual map': ('Restfehlerkarte', '残差图'),
    'Cancelled': ('Abgebrochen', '已取消'),
    'Registration cancelled.': ('Registrierung abgebrochen.', '配准已取消。'),
    'Done in %L1 s': ('Fertig in %L1 s', '用时 %L1 秒完成'),
    'Failed: %1': ('Fehlgeschlagen: %1', '失败：%1'),
    'Registration failed: %1': ('Registrierung fehlgeschlagen: %1', '配准失败：%1'),
    'Source': ('Quelle', '源'),
    'The reconstruction to move: splats, a mesh or points': ('Die zu bewegende Rekonstruktion: Splats, ein Netz oder Punkte', '要移动的重建：高斯点、网格或点云'),
    'Target': ('Ziel', '目标'),
    'The scan of the room it is registered to': ('Der Scan des Raums, auf den registriert wird', '配准所依据的房间扫描'),
    'Preset': ('Voreinstellung', '预设'),
    "paper-realworld: the paper's settings for headset scans; paper-replica: simulated scans; fast: coarser voxels; robust: larger noise bound and budgets": ('paper-realworld: die Einstellungen des Artikels für Headset-Scans; paper-replica: simulierte Scans; fast: gröbere Voxel; robust: größere Rauschgrenze und Budgets', 'paper-realworld：论文中用于头显扫描的设置；paper-replica：模拟扫描；fast：更粗的体素；robust：更大的噪声界与预算'),
    'Coarse': ('Grob', '粗配准'),
    'TLS-clique (TEASER++-style)': ('TLS-Clique (wie TEASER++)', 'TLS 团（TEASER++ 风格）'),
    'TurboClique': ('TurboClique', 'TurboClique 团'),
    'RANSAC': ('RANSAC', 'RANSAC 随机抽样'),
    'FGR': ('FGR', 'FGR 快速全局配准'),
    'None (start from the current pose)': ('Keine (von der aktuellen Lage aus)', '无（从当前位姿开始）'),
    'Fine': ('Fein', '精配准'),
    'VGICP': ('VGICP', 'VGICP 体素化 GICP'),
    'GICP': ('GICP', 'GICP 广义 ICP'),
    'ICP (point to point)': ('ICP (Punkt zu Punkt)', 'ICP（点到点）'),
    'ICP (point to plane)': ('ICP (Punkt zu Ebene)', 'ICP（点到面）'),
    'None': ('Keine', '无'),
    'Filter the source as the Filters panel shows': ('Die Quelle so filtern, wie der Filterbereich zeigt', '按过滤面板的设置过滤源'),
    "On: crop, box, density, opacity and τ as set in the Filters panel. Off: the preset's source filters (the paper's: 10 m crop, 0.2 m / 3 density, τ at the median)": ('An: Zuschnitt, Quader, Dichte, Deckkraft und τ wie im Filterbereich. Aus: die Quellfilter der Voreinstellung (die des Artikels: 10 m Zuschnitt, Dichte 0,2 m / 3, τ beim Median)', '开：裁剪、长方体、密度、不透明度和 τ 均按过滤面板设置。关：使用预设的源过滤（论文的：10 米裁剪、0.2 米 / 3 密度、τ 取中位数）'),
    'Parameters': ('Parameter', '参数'),
    'Run registration': ('Registrierung starten', '运行配准'),
    'Refine from here': ('Von hier verfeinern', '从此处精化'),
    "Only the fine stage, starting from the source's current placement": ('Nur die Feinregistrierung, ab der aktuellen Platzierung der Quelle', '仅运行精配准阶段，从源的当前位置开始'),
    'Method': ('Verfahren', '方法'),
    'Time (s)': ('Zeit (s)', '时间 (秒)'),
    'Fitness': ('Fitness', '吻合度'),
    'RMSE (cm)': ('RMSE (cm)', 'RMSE (厘米)'),
    'Verdict': ('Urteil', '结论'),
    'Display': ('Anzeige', '显示'),
    'Pose': ('Lage', '位姿'),
    'Before': ('Vorher', '之前'),
    'Final': ('Endgültig', '最终'),
    'Animate coarse ↔ final': ('Grob ↔ endgültig animieren', '动画显示粗配准 ↔ 最终'),
    'Contrasting colours (source orange, target blue)': ('Kontrastfarben (Quelle orange, Ziel blau)', '对比色（源橙色，目标蓝色）'),
    'Residual map up to': ('Restfehlerkarte bis', '残差图上限'),
    'Correspondences': ('Korrespondenzen', '对应关系'),
    'Share of the correspondences drawn': ('Anteil der gezeichneten Korrespondenzen', '绘制的对应关系比例'),
    'Export': ('Export', '导出'),
    'Anchored to': ('Verankert an', '锚定于'),
    'Scan frame': ('Rahmen des Scans', '扫描坐标系'),
    'Spatial anchor': ('Räumlicher Anker', '空间锚点'),
    'Anchor name': ('Name des Ankers', '锚点名称'),
    'Anchor UUID': ('UUID des Ankers', '锚点 UUID'),
    'Up axis': ('Hochachse', '向上轴'),
    'Export transform...': ('Transformation exportieren...', '导出变换...'),
    'Report...': ('Bericht...', '报告...'),
    'Align by point pairs...': ('An Punktpaaren ausrichten...', '按点对对齐...'),
    'Open a reconstruction and a scan first.': ('Öffnen Sie zuerst eine Rekonstruktion und einen Scan.', '请先打开一个重建和一个扫描。'),
    'Source and target are the same asset.': ('Quelle und Ziel sind dasselbe Objekt.', '源和目标是同一个资源。'),
    'Registration parameters: %1': ('Registrierungsparameter: %1', '配准参数：%1'),
    'Starting...': ('Startet...', '正在启动...'),
    'Registering %1 to %2 (%3)': ('%1 wird auf %2 registriert (%3)', '正在将 %1 配准到 %2（%3）'),
    'valid, with warnings': ('gültig, mit Warnungen', '有效，但有警告'),
    'No registration selected. Pick a source and a target and press Run.': ('Keine Registrierung gewählt. Wählen Sie Quelle und Ziel und starten Sie.', '未选择配准。请选择源和目标，然后点击运行。'),
    '✘ Registration failed': ('✘ Registrierung fehlgeschlagen', '✘ 配准失败'),
    '⚠ Registered, with doubts': ('⚠ Registriert, mit Zweifeln', '⚠ 已配准，但存疑'),
    '⚠ Doubtful: the pose may be wrong': ('⚠ Zweifelhaft: die Lage kann falsch sein', '⚠ 存疑：位姿可能有误'),
    'doubtful': ('zweifelhaft', '存疑'),
    'Checking the result': ('Ergebnis wird geprüft', '正在检查结果'),
    '✔ Registered': ('✔ Registriert', '✔ 已配准'),
    '%1 % of the source within %2 cm of the scan, RMSE %3 cm': ('%1 % der Quelle innerhalb %2 cm vom Scan, RMSE %3 cm', '%1 % 的源点距扫描不超过 %2 厘米，RMSE %3 厘米'),
    'Residuals: %1 % within 1 cm, %2 % within 2 cm, %3 % within 5 cm (median %4 cm)': ('Restfehler: %1 % innerhalb 1 cm, %2 % innerhalb 2 cm, %3 % innerhalb 5 cm (Median %4 cm)', '残差：%1 % 在 1 厘米内，%2 % 在 2 厘米内，%3 % 在 5 厘米内（中位数 %4 厘米）'),
    '%1 in %L2 s · %L3 → %L4 source points, %L5 → %L6 scan points · %L7 correspondences, %L8 coarse inliers\nrotation (w x y z) %L9 %L10 %L11 %L12 · translation %L13 %L14 %L15 m': ('%1 in %L2 s · %L3 → %L4 Quellpunkte, %L5 → %L6 Scanpunkte · %L7 Korrespondenzen, %L8 grobe Inlier\nRotation (w x y z) %L9 %L10 %L11 %L12 · Translation %L13 %L14 %L15 m', '%1，用时 %L2 秒 · 源点 %L3 → %L4，扫描点 %L5 → %L6 · %L7 个对应关系，%L8 个粗配准内点\n旋转 (w x y z) %L9 %L10 %L11 %L12 · 平移 %L13 %L14 %L15 米'),
    'No residuals': ('Keine Restfehler', '无残差'),
    '%1 cm': ('%1 cm', '%1 厘米'),
    '≥ %1 cm': ('≥ %1 cm', '≥ %1 厘米'),
    'cm to scan': ('cm zum Scan', '到扫描的厘米数'),
    '3D Slider preview': ('3D-Slider-Vorschau', '3D 滑块预览'),
    "The target seen through a hemisphere in the source, as in the headset; drag the sphere's handles to move and size it": ('Das Ziel durch eine Halbkugel in der Quelle gesehen, wie im Headset; ziehen Sie an den Griffen der Kugel, um sie zu verschieben und zu skalieren', '如同在头显中一样，通过源中的半球观察目标；拖动球体的手柄可移动并调整大小'),
    'Inverted': ('Umgekehrt', '反转'),
    'to the nearest scan point': ('zum nächsten Scanpunkt', '到最近的扫描点'),
    "to the scan's local plane": ('zur lokalen Ebene des Scans', '到扫描的局部平面'),
    "Nearest point: cloud-to-cloud distance (includes the scan's point spacing). Local plane: distance to the plane through the 8 nearest scan points": ('Nächster Punkt: Abstand Wolke zu Wolke (enthält den Punktabstand des Scans). Lokale Ebene: Abstand zur Ebene durch die 8 nächsten Scanpunkte', '最近点：点云到点云的距离（包含扫描的点间距）。局部平面：到经过最近 8 个扫描点的平面的距离'),
    'Residuals: %1': ('Restfehler: %1', '残差：%1'),
    'Move and turn with handles in the viewport': ('Mit Griffen in der Ansicht verschieben und drehen', '在视图中用手柄移动和旋转'),
    'Move with handles': ('Mit Griffen verschieben', '用手柄移动'),
    'cm': ('cm', '厘米'),
    'max clique %L1 (exact)': ('größte Clique %L1 (exakt)', '最大团 %L1（精确）'),
    'max clique %L1 (the exact search hit its time budget: the best found)': ('größte Clique %L1 (die exakte Suche erreichte ihr Zeitbudget: die beste gefundene)', '最大团 %L1（精确搜索已用尽时间预算：为已找到的最佳）'),
    'Filtering %L1 splats...': ('%L1 Splats werden gefiltert...', '正在过滤 %L1 个高斯点...'),
    "Show the filters in the view": ("Filter in der Ansicht zeigen", "在视图中显示过滤效果"),
    "Off: the reconstruction as captured. On: what the filters below remove is hidden, dimmed or shown in red.":
        ("Aus: die Rekonstruktion wie aufgenommen. An: was die Filter unten entfernen, wird ausgeblendet, abgedunkelt oder rot gezeigt.",
         "关闭：按拍摄原样显示重建。开启：下方过滤器去除的部分将被隐藏、变暗或以红色显示。"),
    "Registration filters its source with the preset's defaults (the paper's: τ = median ρ, 10 m crop, density 0.2 m × 3) unless the Registration panel is set to use these.":
        ("Die Registrierung filtert ihre Quelle mit den Vorgaben des Presets (die des Artikels: τ = Median ρ, 10-m-Zuschnitt, Dichte 0,2 m × 3), "
         "sofern die Registrierungsleiste nicht diese hier verwenden soll.",
         "除非在配准面板中设置使用这些设置，配准会用预设的默认值过滤源（论文的默认值：τ = ρ 中位数、10 米裁剪、密度 0.2 米 × 3）。"),
    "Some files of this project now read into the world frame differently (units or up axis); their placements and registrations were converted to match.":
        ("Einige Dateien dieses Projekts werden jetzt anders in das Weltkoordinatensystem gelesen (Einheiten oder Hochachse); "
         "ihre Platzierungen und Registrierungen wurden entsprechend umgerechnet.",
         "此项目中的部分文件现在以不同方式读入世界坐标系（单位或向上轴）；其放置和配准已相应转换。"),
    "Main toolbar": ("Hauptwerkzeugleiste", "主工具栏"),
    "&Panels": ("&Bereiche", "面板(&P)"),
    "Register": ("Registrieren", "配准"),
    "Register the chosen source to the chosen target (Registration panel)":
        ("Die gewählte Quelle auf das gewählte Ziel registrieren (Registrierungsbereich)", "将所选源配准到所选目标（配准面板）"),
    "Report": ("Bericht", "报告"),
    "Write a PDF report of the selected (or last) registration":
        ("Einen PDF-Bericht der gewählten (oder letzten) Registrierung schreiben", "为所选（或最后一次）配准生成 PDF 报告"),
    "Report written to %1": ("Bericht geschrieben nach %1", "报告已写入 %1"),
    "No PDF viewer could be started; the report is at %1":
        ("Kein PDF-Betrachter ließ sich starten; der Bericht liegt unter %1", "无法启动 PDF 查看器；报告位于 %1"),
    "Remove %1": ("%1 entfernen", "移除 %1"),
    "Removed %1 from the scene (Edit > Undo brings it back)":
        ("%1 aus der Szene entfernt (Bearbeiten > Rückgängig holt es zurück)", "已从场景中移除 %1（编辑 > 撤销可恢复）"),
    "Put %1 back into the scene": ("%1 wieder in die Szene gesetzt", "已将 %1 放回场景"),
    "Register first: the report is of a registration":
        ("Zuerst registrieren: der Bericht gilt einer Registrierung", "请先配准：报告针对一次配准"),
    "Unsaved changes": ("Ungespeicherte Änderungen", "未保存的更改"),
    "This session has changes that are in no project. Save them as a project?":
        ("Diese Sitzung hat Änderungen, die in keinem Projekt stehen. Als Projekt speichern?", "此会话有尚未保存到任何项目的更改。是否另存为项目？"),
    "Save the changes to %1?": ("Änderungen an %1 speichern?", "保存对 %1 的更改？"),
    "Remove from the scene": ("Aus der Szene entfernen", "从场景中移除"),
    "Source filters (the reconstruction)": ("Quellfilter (die Rekonstruktion)", "源过滤器（重建）"),
    "Target filters (the scan)": ("Zielfilter (der Scan)", "目标过滤器（扫描）"),
    "Features and matching": ("Merkmale und Zuordnung", "特征与匹配"),
    "Fine stage": ("Feinregistrierung", "精配准"),
    "Sampling and verdict": ("Abtastung und Urteil", "采样与判定"),
    "Use these filters": ("Diese Filter anwenden", "使用这些过滤器"),
    "auto": ("automatisch", "自动"),
    "The %L1 m radius crop left out %L2 of the source's %L3 points (%4 %)":
        ("Der Zuschnitt mit %L1 m Radius ließ %L2 der %L3 Quellpunkte weg (%4 %)", "%L1 米半径裁剪舍去了源的 %L3 个点中的 %L2 个（%4 %）"),
    "cost %L1 → %L2": ("Kosten %L1 → %L2", "代价 %L1 → %L2"),
    "As placed (moved since)": ("Wie platziert (seitdem bewegt)", "当前放置（此后已移动）"),
    "Fitness: %L1 % of the fine stage's sample within %L2 cm of the scan, RMSE %L3 cm":
        ("Fitness: %L1 % der Stichprobe der Feinregistrierung innerhalb %L2 cm vom Scan, RMSE %L3 cm",
         "适配度：精配准样本中 %L1 % 的点距扫描不超过 %L2 厘米，RMSE %L3 厘米"),
    "No result: no point of the fine stage's sample lies within %L1 cm of the scan":
        ("Kein Ergebnis: kein Punkt der Stichprobe liegt innerhalb %L1 cm vom Scan", "无结果：精配准样本中没有点距扫描在 %L1 厘米以内"),
    "Every source point: %L1 % within 1 cm, %L2 % within 2 cm, %L3 % within 5 cm (median %L4 cm)":
        ("Alle Quellpunkte: %L1 % innerhalb 1 cm, %L2 % innerhalb 2 cm, %L3 % innerhalb 5 cm (Median %L4 cm)",
         "全部源点：%L1 % 在 1 厘米内，%L2 % 在 2 厘米内，%L3 % 在 5 厘米内（中位数 %L4 厘米）"),
    "The median distance is beyond the fitness distance: the scan may be sparser than the source (LiDAR lines), or the pose off where the sample did not look":
        ("Der Median liegt über dem Fitness-Abstand: der Scan ist vielleicht dünner als die Quelle (LiDAR-Zeilen) "
         "oder die Lage dort falsch, wo die Stichprobe nicht hinsah",
         "中位距离超过了适配距离：扫描可能比源更稀疏（激光雷达扫描线），或在样本未覆盖处位姿有误"),
    "%L1 cm": ("%L1 cm", "%L1 厘米"),
    "≥ %L1 cm": ("≥ %L1 cm", "≥ %L1 厘米"),
    "No documentation viewer could be started; the documentation is in %1":
        ("Kein Betrachter für die Dokumentation ließ sich starten; sie liegt in %1", "无法启动文档查看器；文档位于 %1"),
    "the source tree's docs/ folder": ("dem Ordner docs/ des Quellbaums", "源代码树的 docs/ 文件夹"),
    "&Documentation": ("&Dokumentation", "文档(&D)"),
    "&Language": ("&Sprache", "语言(&L)"),
    "The studio: panels, registration, export": ("Das Studio: Bereiche, Registrierung, Export", "工作室：面板、配准、导出"),
    "World frame, units and up axes of every format": ("Weltkoordinaten, Einheiten und Hochachsen jedes Formats", "世界坐标系、各格式的单位与向上轴"),
    "The registration result document": ("Das Dokument des Registrierungsergebnisses", "配准结果文档"),
    "The registration report": ("Der Registrierungsbericht", "配准报告"),
    "Benchmarks and their figures": ("Benchmarks und ihre Zahlen", "基准测试及其数据"),
    "<b>MR-Compare Studio %1</b><br>Compare 3D reconstructions (3D Gaussian splats, meshes) with a scan of the room they came from: register them, inspect the result, export the transform for the headset.":
        ("<b>MR-Compare Studio %1</b><br>3D-Rekonstruktionen (3D-Gaussian-Splats, Netze) mit einem Scan des Raums vergleichen, aus dem sie stammen: "
         "registrieren, das Ergebnis prüfen, die Transformation für das Headset exportieren.",
         "<b>MR-Compare Studio %1</b><br>将三维重建（三维高斯点、网格）与其来源房间的扫描进行比较：配准、检查结果、为头显导出变换。"),
    "The documentation was not found beside the program.": ("Die Dokumentation wurde neben dem Programm nicht gefunden.", "未在程序旁找到文档。"),
    "Command line: <tt>mrcompare --help</tt>. Built with Qt %1, VTK, PCL, OpenCV and assimp.":
        ("Kommandozeile: <tt>mrcompare --help</tt>. Gebaut mit Qt %1, VTK, PCL, OpenCV und assimp.",
         "命令行：<tt>mrcompare --help</tt>。基于 Qt %1、VTK、PCL、OpenCV 和 assimp 构建。"),
    "Source, own frame (m)": ("Quelle, eigenes System (m)", "源，自身坐标系（米）"),
    "Target, own frame (m)": ("Ziel, eigenes System (m)", "目标，自身坐标系（米）"),
    "Nudge the source (world axes: x right, y up, z towards the Front view; turns about the source's centre)":
        ("Quelle verschieben (Weltachsen: x rechts, y oben, z zur Vorderansicht; Drehung um die Mitte der Quelle)",
         "微调源（世界坐标轴：x 向右，y 向上，z 朝向前视图；绕源的中心旋转）"),
    "Choose a source and a target in the Registration panel first":
        ("Zuerst Quelle und Ziel im Registrierungsbereich wählen", "请先在配准面板中选择源和目标"),
    "Next: double-click a point on the source (%1)": ("Als Nächstes: einen Punkt der Quelle doppelklicken (%1)", "下一步：双击源上的一个点（%1）"),
    "Next: double-click the same point on the target (%1)":
        ("Als Nächstes: denselben Punkt im Ziel doppelklicken (%1)", "下一步：双击目标上的同一点（%1）"),
    "Point (%L1, %L2, %L3) m in the world frame": ("Punkt (%L1; %L2; %L3) m im Weltsystem", "世界坐标系中的点 (%L1, %L2, %L3) 米"),
    "Filter change": ("Filteränderung", "过滤器更改"),
    "m": ("m", "米"),
    "mm": ("mm", "毫米"),
    "px": ("px", "像素"),
    "s": ("s", "秒"),
    "deg": ("°", "°"),
    "Fit at this pose: %L1 % of the source within 5 cm of the target, %L2 % within 2 cm, median %L3 cm (%L4 points)":
        ("Passung in dieser Lage: %L1 % der Quelle innerhalb 5 cm vom Ziel, %L2 % innerhalb 2 cm, Median %L3 cm (%L4 Punkte)",
         "此位姿下的贴合度：源的 %L1 % 距目标不超过 5 厘米，%L2 % 不超过 2 厘米，中位数 %L3 厘米（%L4 个点）"),
    "Headset: mrcompare-xr did not start (%1)": ("Headset: mrcompare-xr ist nicht gestartet (%1)", "头显：mrcompare-xr 未能启动（%1）"),
    "the headset process crashed; the studio goes on": ("der Headset-Prozess ist abgestürzt; das Studio läuft weiter", "头显进程已崩溃；工作室继续运行"),
    "the session ended": ("die Sitzung ist beendet", "会话已结束"),
    "mrcompare-xr exited with status %1": ("mrcompare-xr endete mit Status %1", "mrcompare-xr 以状态 %1 退出"),
    "Headset: ended: %1": ("Headset: beendet: %1", "头显：已结束：%1"),
    "Headset: mrcompare-xr is not installed beside the studio": ("Headset: mrcompare-xr ist nicht neben dem Studio installiert", "头显：工作室旁未安装 mrcompare-xr"),
    "Headset: looking for the runtime and the headset...": ("Headset: suche Laufzeitumgebung und Headset...", "头显：正在查找运行时和头显..."),
    "Headset: running (%1)": ("Headset: läuft (%1)", "头显：运行中（%1）"),
    "Stop headset": ("Headset beenden", "停止头显"),
    "Open in headset": ("Im Headset öffnen", "在头显中打开"),
    "End the headset session": ("Die Headset-Sitzung beenden", "结束头显会话"),
    "Show the registered reconstructions over the room in the headset, with the 3D Slider":
        ("Die registrierten Rekonstruktionen im Headset über dem Raum zeigen, mit dem 3D-Slider", "在头显中将已配准的重建叠加在房间上显示，并带有 3D 滑块"),
    "Headset: ending the session...": ("Headset: beende die Sitzung...", "头显：正在结束会话..."),
    "Open a reconstruction and its scan, and register them, before opening the headset":
        ("Vor dem Headset eine Rekonstruktion und ihren Scan öffnen und registrieren", "打开头显前，请先打开重建及其扫描并进行配准"),
    "mrcompare-xr is not installed beside the studio (%1).": ("mrcompare-xr ist nicht neben dem Studio installiert (%1).", "工作室旁未安装 mrcompare-xr（%1）。"),
    "No OpenXR runtime is active. Runtimes that work: Meta Quest Link on Windows (with its developer runtime features and passthrough over Link on), WiVRn or Monado on Linux, SteamVR (without passthrough).\n\nOpen the session in MR-Compare's headset simulator instead?":
        ("Keine OpenXR-Laufzeitumgebung ist aktiv. Es funktionieren: Meta Quest Link unter Windows (mit eingeschalteten Entwickler-Laufzeitfunktionen und Passthrough über Link), WiVRn oder Monado unter Linux, SteamVR (ohne Passthrough).\n\nDie Sitzung stattdessen im Headset-Simulator von MR-Compare öffnen?",
         "没有活动的 OpenXR 运行时。可用的运行时：Windows 上的 Meta Quest Link（需开启开发者运行时功能和通过 Link 的透视），Linux 上的 WiVRn 或 Monado，SteamVR（无透视）。\n\n改为在 MR-Compare 的头显模拟器中打开会话？"),
    "Headset: no OpenXR runtime is active": ("Headset: keine OpenXR-Laufzeitumgebung ist aktiv", "头显：没有活动的 OpenXR 运行时"),
    "no line to the headset session (%1): it runs without one":
        ("keine Verbindung zur Headset-Sitzung (%1): sie läuft ohne", "无法连接头显会话（%1）：会话将在无连接的情况下运行"),
    "Headset: waiting for the headset (put it on)": ("Headset: warte auf das Headset (bitte aufsetzen)", "头显：正在等待头显（请戴上）"),
    # The study window (studio/study/)
    "Answer": ("Antwort", "回答"),
    "Not answered yet": ("Noch nicht beantwortet", "尚未回答"),
    "%1, %2 (%3)": ("%1, %2 (%3)", "%1，%2（%3）"),
    "replaced %1, %2 (%3)": ("ersetzte %1, %2 (%3)", "替换了 %1，%2（%3）"),
    "%1 is not on this scale (%2 to %3)": ("%1 liegt nicht auf dieser Skala (%2 bis %3)", "%1 不在此量表上（%2 至 %3）"),
    "Answers are never deleted: type the right value to change it (the earlier one is kept as history)":
        ("Antworten werden nie gelöscht: Geben Sie den richtigen Wert ein, um sie zu ändern (der frühere bleibt im Verlauf)",
         "回答永不删除：输入正确的值即可更改（之前的值保留为历史记录）"),
    "Everything in this room is answered": ("In diesem Raum ist alles beantwortet", "此房间的所有问题均已回答"),
    "Saved: %1 %2 = %3": ("Gespeichert: %1 %2 = %3", "已保存：%1 %2 = %3"),
    "Not saved: %1": ("Nicht gespeichert: %1", "未保存：%1"),
    "Typed: %1 (Enter stores it)": ("Eingegeben: %1 (Eingabetaste speichert)", "已输入：%1（按回车保存）"),
    "Participant": ("Teilnehmer/in", "参与者"),
    "Room": ("Raum", "房间"),
    "Questionnaire": ("Fragebogen", "问卷"),
    "Next unanswered": ("Nächste offene Frage", "下一个未回答"),
    "in the simulator": ("im Simulator", "在模拟器中"),
    "Questionnaire in the headset": ("Fragebogen im Headset", "头显中的问卷"),
    "Open or close the questionnaire panel in the headset": ("Das Fragebogenfeld im Headset öffnen oder schließen", "在头显中打开或关闭问卷面板"),
    "%1 (room %2 of %3)": ("%1 (Raum %2 von %3)", "%1（第 %2 个房间，共 %3 个）"),
    "Show %1": ("%1 zeigen", "显示 %1"),
    "Order: %1": ("Reihenfolge: %1", "顺序：%1"),
    "End headset session": ("Headset-Sitzung beenden", "结束头显会话"),
    "Start headset session": ("Headset-Sitzung starten", "开始头显会话"),
    "No headset": ("Kein Headset", "无头显"),
    "The headset shows nothing of this study now": ("Das Headset zeigt gerade nichts aus dieser Studie", "头显当前未显示本研究的内容"),
    "The headset shows %1 (%2 in %3)": ("Das Headset zeigt %1 (%2 in %3)", "头显正在显示 %1（%2，在 %3）"),
    "The study cannot be read: %1": ("Die Studie kann nicht gelesen werden: %1", "无法读取研究：%1"),
    "Scale %1 to %2: %3": ("Skala %1 bis %2: %3", "量表 %1 至 %2：%3"),
    "%1 of %2 answered in this room": ("%1 von %2 in diesem Raum beantwortet", "此房间已回答 %1 / %2"),
    "S&tudy": ("S&tudie", "研究(&T)"),
    "Study and &experimenter console...": ("Studie und &Versuchsleiterkonsole...", "研究与实验员控制台(&E)..."),
    "A room's project": ("Das Projekt eines Raums", "房间的项目"),
    "Order file": ("Reihenfolgedatei", "顺序文件"),
    "CSV (*.csv *.txt)": ("CSV (*.csv *.txt)", "CSV (*.csv *.txt)"),
    "Name": ("Name", "名称"),
    "Conditions": ("Bedingungen", "条件"),
    "Rooms": ("Räume", "房间"),
    "Participants": ("Teilnehmende", "参与者"),
    "Order": ("Reihenfolge", "顺序"),
    "Questionnaires": ("Fragebögen", "问卷"),
    "the methods compared, comma-separated: splatfacto, mcmc, postshot":
        ("die verglichenen Verfahren, durch Kommas getrennt: splatfacto, mcmc, postshot", "所比较的方法，以逗号分隔：splatfacto, mcmc, postshot"),
    "From the open project": ("Aus dem offenen Projekt", "来自打开的项目"),
    "One condition per reconstruction of the open project, named after its file":
        ("Eine Bedingung je Rekonstruktion des offenen Projekts, nach ihrer Datei benannt", "打开的项目中每个重建对应一个条件，以其文件命名"),
    "Project (its assets are the conditions' reconstructions)":
        ("Projekt (seine Objekte sind die Rekonstruktionen der Bedingungen)", "项目（其资源即各条件的重建）"),
    "Add the open project": ("Offenes Projekt hinzufügen", "添加打开的项目"),
    "Add a project...": ("Projekt hinzufügen...", "添加项目..."),
    "Remove": ("Entfernen", "移除"),
    "Latin square (the paper's)": ("Lateinisches Quadrat (wie in der Arbeit)", "拉丁方（论文所用）"),
    "Williams design (balanced for carry-over)": ("Williams-Design (ausbalanciert für Übertragungseffekte)", "Williams 设计（平衡遗留效应）"),
    "From an order file": ("Aus einer Reihenfolgedatei", "来自顺序文件"),
    "CSV: participant,room,conditions (names, or letters such as ABECD)":
        ("CSV: Teilnehmer,Raum,Bedingungen (Namen oder Buchstaben wie ABECD)", "CSV：参与者,房间,条件（名称，或 ABECD 这样的字母）"),
    "Browse...": ("Durchsuchen...", "浏览..."),
    "Visual consistency (8 items, 7 points, per reconstruction)":
        ("Visuelle Übereinstimmung (8 Fragen, 7 Stufen, je Rekonstruktion)", "视觉一致性（8 题，7 级，每个重建）"),
    "Perceived alignment (4 items, 5 points, per reconstruction)":
        ("Wahrgenommene Ausrichtung (4 Fragen, 5 Stufen, je Rekonstruktion)", "感知对齐（4 题，5 级，每个重建）"),
    "NASA-TLX after each room": ("NASA-TLX nach jedem Raum", "每个房间后的 NASA-TLX"),
    "with the 15 pairwise weights": ("mit den 15 Paarvergleichen", "含 15 项两两比较权重"),
    "SSQ after each room (16 items, 0-3)": ("SSQ nach jedem Raum (16 Fragen, 0-3)", "每个房间后的 SSQ（16 题，0-3）"),
    "UMUX-LITE after each room": ("UMUX-LITE nach jedem Raum", "每个房间后的 UMUX-LITE"),
    "The participant also rates the reconstructions in the headset (else the experimenter enters them)":
        ("Die Teilnehmenden bewerten die Rekonstruktionen auch im Headset (sonst gibt die Versuchsleitung sie ein)",
         "参与者也在头显中为重建评分（否则由实验员录入）"),
    "Preview orders": ("Reihenfolgen anzeigen", "预览顺序"),
    "Save as new study...": ("Als neue Studie speichern...", "另存为新研究..."),
    "Apply to the open study": ("Auf die offene Studie anwenden", "应用到打开的研究"),
    "Participants already in the study keep their orders; new ones get the design's next orders":
        ("Teilnehmende in der Studie behalten ihre Reihenfolgen; neue erhalten die nächsten des Designs",
         "研究中已有的参与者保留其顺序；新参与者获得设计中的后续顺序"),
    "Choose the order file": ("Wählen Sie die Reihenfolgedatei", "请选择顺序文件"),
    "Room %1": ("Raum %1", "房间 %1"),
    "Open study": ("Studie öffnen", "打开研究"),
    "MR-Compare studies (*.mrcstudy)": ("MR-Compare-Studien (*.mrcstudy)", "MR-Compare 研究 (*.mrcstudy)"),
    "Export the study as CSV into": ("Die Studie als CSV exportieren nach", "将研究导出为 CSV 到"),
    "New study": ("Neue Studie", "新研究"),
    "Study %1 - MR-Compare Studio": ("Studie %1 - MR-Compare Studio", "研究 %1 - MR-Compare Studio"),
    "Study - MR-Compare Studio": ("Studie - MR-Compare Studio", "研究 - MR-Compare Studio"),
    "Study file: %1": ("Studiendatei: %1", "研究文件：%1"),
    "No study open: plan one (and save it as a new study), or open one":
        ("Keine Studie offen: Planen Sie eine (und speichern Sie sie als neue Studie) oder öffnen Sie eine",
         "未打开研究：请规划一个（并另存为新研究），或打开一个"),
    "Open study...": ("Studie öffnen...", "打开研究..."),
    "Export CSV...": ("CSV exportieren...", "导出 CSV..."),
    "Report...": ("Bericht...", "报告..."),
    "exit status %1": ("Exit-Status %1", "退出状态 %1"),
    "the viewpoints (COLMAP cameras.txt and images.txt, or a TUM trajectory)":
        ("die Blickpunkte (COLMAP cameras.txt und images.txt, oder eine TUM-Trajektorie)", "视点（COLMAP cameras.txt 和 images.txt，或 TUM 轨迹）"),
    "the trajectory's camera (fx,fy,cx,cy) and image size (WIDTHxHEIGHT)":
        ("die Kamera der Trajektorie (fx,fy,cx,cy) und die Bildgröße (BREITExHÖHE)", "轨迹的相机（fx,fy,cx,cy）和图像尺寸（宽x高）"),
    "Or a TUM trajectory": ("Oder eine TUM-Trajektorie", "或 TUM 轨迹"),
    "Its camera: fx,fy,cx,cy": ("Ihre Kamera: fx,fy,cx,cy", "其相机：fx,fy,cx,cy"),
    "Its image size": ("Ihre Bildgröße", "其图像尺寸"),
    "LPIPS model, ONNX (optional)": ("LPIPS-Modell, ONNX (optional)", "LPIPS 模型，ONNX（可选）"),
    "%1 failed: %2": ("%1 fehlgeschlagen: %2", "%1 失败：%2"),
    "mrcompare did not start (%1); it belongs in the studio's folder":
        ("mrcompare ist nicht gestartet (%1); es gehört in den Ordner des Studios", "mrcompare 未启动（%1）；它应位于工作室程序所在的文件夹"),
    "a reconstruction (open one in the studio)": ("eine Rekonstruktion (im Studio öffnen)", "一个重建（在工作室中打开）"),
    "the viewpoints (COLMAP cameras.txt and images.txt)": ("die Blickpunkte (COLMAP cameras.txt und images.txt)", "视点（COLMAP cameras.txt 和 images.txt）"),
    "the folder of images of the same views": ("den Ordner mit Bildern derselben Ansichten", "相同视图的图像文件夹"),
    "an output folder": ("einen Ausgabeordner", "一个输出文件夹"),
    "Nothing was evaluated: give %1": ("Nichts wurde ausgewertet: %1 angeben", "未进行评估：请提供%1"),
    "Nothing was evaluated: %1 cannot be written": ("Nichts wurde ausgewertet: %1 kann nicht geschrieben werden", "未进行评估：无法写入 %1"),
    "Rendering the viewpoints": ("Blickpunkte werden gerendert", "正在渲染视点"),
    "Comparing with the images": ("Vergleich mit den Bildern", "正在与图像比较"),
    "Measuring at the markers": ("Messung an den Markern", "正在标记处测量"),
    "Visual consistency": ("Visuelle Übereinstimmung", "视觉一致性"),
    "Registration error at the markers": ("Registrierungsfehler an den Markern", "标记处的配准误差"),
    "Left out": ("Ausgelassen", "已略去"),
    "Evaluated: the tables and pictures are in %1": ("Ausgewertet: die Tabellen und Bilder liegen in %1", "已评估：表格和图片位于 %1"),
    "Evaluate - MR-Compare Studio": ("Auswerten - MR-Compare Studio", "评估 - MR-Compare Studio"),
    "Reconstruction": ("Rekonstruktion", "重建"),
    "Viewpoints: cameras.txt": ("Blickpunkte: cameras.txt", "视点：cameras.txt"),
    "Viewpoints: images.txt": ("Blickpunkte: images.txt", "视点：images.txt"),
    "Images of the views": ("Bilder der Ansichten", "视图的图像"),
    "Output folder": ("Ausgabeordner", "输出文件夹"),
    "Marker camera (optional)": ("Markerkamera (optional)", "标记相机（可选）"),
    "DISTS model, ONNX (optional)": ("DISTS-Modell, ONNX (optional)", "DISTS 模型，ONNX（可选）"),
    "Marker size": ("Markergröße", "标记尺寸"),
    # The asset facts (studio/scene/asset_facts.cpp)
    "metres": ("Meter", "米"),
    "centimetres": ("Zentimeter", "厘米"),
    "millimetres": ("Millimeter", "毫米"),
    "inches": ("Zoll", "英寸"),
    "feet": ("Fuß", "英尺"),
    "format": ("Format", "格式"),
    "3D Gaussian splats": ("3D-Gaussian-Splats", "3D 高斯泼溅"),
    "triangle mesh": ("Dreiecksnetz", "三角网格"),
    "point cloud": ("Punktwolke", "点云"),
    "read by the '%1' importer": ("gelesen vom Importer „%1“", "由“%1”导入器读取"),
    "file size": ("Dateigröße", "文件大小"),
    "%1; in memory %2": ("%1; im Speicher %2", "%1；内存中 %2"),
    "splats": ("Splats", "泼溅"),
    "vertices": ("Eckpunkte", "顶点"),
    "points": ("Punkte", "点"),
    "faces": ("Flächen", "面"),
    "%1; %n texture(s)": (("%1; %n Textur", "%1; %n Texturen"), ("%1；%n 个纹理",)),
    ", scaled to metres": (", in Meter umgerechnet", "，已换算为米"),
    "; the file's up axis %1": ("; Hochachse der Datei %1", "；文件的向上轴 %1"),
    "units": ("Einheiten", "单位"),
    "up": ("Hochachse", "向上轴"),
    "+y, as in the file": ("+y, wie in der Datei", "+y，与文件相同"),
    "the file's %1, turned to the world's +y": ("%1 der Datei, zur +y-Achse der Welt gedreht", "文件的 %1，已转到世界的 +y"),
    "bounds (m)": ("Grenzen (m)", "范围（米）"),
    "bounds": ("Grenzen", "范围"),
    "size (m)": ("Größe (m)", "尺寸（米）"),
    "size": ("Größe", "尺寸"),
    "normals": ("Normalen", "法线"),
    "colours": ("Farben", "颜色"),
    "yes": ("ja", "是"),
    "no": ("nein", "否"),
    "scalar fields": ("Skalarfelder", "标量字段"),
    "SH degree": ("SH-Grad", "SH 阶数"),
    "2D Gaussians (surfels)": ("2D-Gauß-Verteilungen (Surfels)", "2D 高斯（面元）"),
    "antialiased": ("kantengeglättet", "抗锯齿"),
    "axes": ("Achsen", "坐标轴"),
    "mean opacity": ("mittlere Deckkraft", "平均不透明度"),
    "anisotropy ρ": ("Anisotropie ρ", "各向异性 ρ"),
    "min %1  median %2  max %3": ("Min. %1  Median %2  Max. %3", "最小 %1  中位数 %2  最大 %3"),
    "log10 ρ histogram (half decades from %1 to %2)": ("log10-ρ-Histogramm (halbe Dekaden von %1 bis %2)", "log10 ρ 直方图（半个数量级，从 %1 到 %2）"),
    "warning: %1": ("Warnung: %1", "警告：%1"),
    # The registration parameters: labels (studio/widgets/parameter_editor.cpp) and descriptions
    # (core/src/registration/pipeline_parameters.cpp, marked with mrc::translatable)
    "Crop radius": ("Zuschnittradius", "裁剪半径"),
    "Verdict: the search for a better place": ("Urteil: Suche nach einer besseren Stelle", "判定：寻找更好的位置"),
    "Verdict: turned placements": ("Urteil: gedrehte Lagen", "判定：旋转后的位姿"),
    "Density cell": ("Dichtezelle", "密度单元"),
    "Density min points": ("Mindestpunkte je Dichtezelle", "密度最少点数"),
    "Density": ("Dichtefilter", "密度过滤"),
    "Tau": ("Tau (τ)", "τ"),
    "Min opacity": ("Mindestdeckkraft", "最小不透明度"),
    "Mesh surface samples": ("Oberflächenproben des Netzes", "网格表面采样数"),
    "Voxel": ("Voxel", "体素"),
    "Normal radius": ("Normalenradius", "法线半径"),
    "Fpfh radius": ("FPFH-Radius", "FPFH 半径"),
    "Mutual": ("Gegenseitig", "互为最近"),
    "Min mutual matches": ("Mindestzahl gegenseitiger Zuordnungen", "最少互为最近匹配数"),
    "One way when unreliable": ("Einseitig, wenn unzuverlässig", "不可靠时用单向匹配"),
    "Ratio": ("Verhältnistest", "比率检验"),
    "Max keypoints": ("Höchstzahl Schlüsselpunkte", "最多关键点数"),
    "Max correspondences": ("Höchstzahl Korrespondenzen", "最多对应数"),
    "Noise bound": ("Rauschgrenze", "噪声界限"),
    "Max clique time": ("Zeitbudget der Cliquensuche", "最大团搜索时间"),
    "Estimate scale": ("Maßstab schätzen", "估计尺度"),
    "Min inliers": ("Mindestzahl Inlier", "最少内点数"),
    "Compatibility": ("Verträglichkeit", "相容性"),
    "Pivots": ("Pivots", "枢轴数"),
    "Inlier threshold": ("Inlier-Schwelle", "内点阈值"),
    "Iterations": ("Iterationen", "迭代次数"),
    "Inlier distance": ("Inlier-Abstand", "内点距离"),
    "Min sample distance": ("Mindestabstand der Stichprobe", "最小采样距离"),
    "Seed": ("Startwert", "随机种子"),
    "Max correspondence": ("Höchster Paarabstand", "最大对应距离"),
    "Voxel resolution": ("Voxelauflösung", "体素分辨率"),
    "Covariance neighbours": ("Nachbarn für die Kovarianz", "协方差邻点数"),
    "Max iterations": ("Höchstzahl Iterationen", "最大迭代次数"),
    "Fine voxel": ("Voxel der Feinstufe", "精配准体素"),
    "Fitness distance": ("Fitness-Abstand", "适配距离"),
    "Shift search": ("Verschiebungssuche", "平移搜索"),
    "Max profile shift": ("Höchste Profilverschiebung", "最大剖面平移"),
    "Try turns": ("Drehungen prüfen", "尝试旋转"),
    "Min fitness": ("Mindest-Fitness", "最低适配度"),
    "Anisotropy threshold: keep splats with min σ / max σ at most this; -1 = the median (paper's default)":
        ("Anisotropieschwelle: Splats mit min σ / max σ höchstens diesem Wert behalten; -1 = der Median (Vorgabe des Papers)",
         "各向异性阈值：保留最小 σ / 最大 σ 不超过此值的泼溅；-1 = 中位数（论文默认）"),
    "Cell size of the scan's density filter (paper: 0.2 m)": ("Zellgröße des Dichtefilters des Scans (Paper: 0,2 m)", "扫描密度过滤的单元大小（论文：0.2 米）"),
    "FGR iterations (FGR's default: 64)": ("FGR-Iterationen (FGR-Vorgabe: 64)", "FGR 迭代次数（FGR 默认：64）"),
    "Keep only matches that are each other's nearest in feature space":
        ("Nur Zuordnungen behalten, die im Merkmalsraum gegenseitig die nächsten sind", "只保留在特征空间中互为最近的匹配"),
    "Lowe's ratio test threshold (1 = off; off by default: rooms are repetitive)":
        ("Schwelle von Lowes Verhältnistest (1 = aus; standardmäßig aus: Räume wiederholen sich)", "Lowe 比率检验阈值（1 = 关闭；默认关闭：房间结构重复）"),
    "Meshes: register this many area-weighted samples of the surface (0 = the mesh's vertices)":
        ("Netze: so viele flächengewichtete Proben der Oberfläche registrieren (0 = die Eckpunkte des Netzes)",
         "网格：配准这么多按面积加权的表面采样点（0 = 网格顶点）"),
    "Neighbours for each point's covariance (GICP, VGICP)": ("Nachbarn für die Kovarianz jedes Punkts (GICP, VGICP)", "每个点协方差的邻点数（GICP、VGICP）"),
    "Verdict: how far a turned placement may move along each of the scan's axes to lay its profile over the scan's, each way":
        ("Urteil: wie weit eine gedrehte Lage entlang jeder Scanachse rücken darf, um ihr Profil auf das des Scans zu legen, in jede Richtung",
         "判定：旋转后的位姿沿扫描各轴可移动多远以使其剖面与扫描的剖面重合（每个方向）"),
    "A source point within this of the scan counts as an inlier of the result":
        ("Ein Quellpunkt innerhalb dieses Abstands zum Scan zählt als Inlier des Ergebnisses", "距扫描在此距离以内的源点计为结果的内点"),
    "Apply the density filter to the scan (removes transient returns)":
        ("Den Dichtefilter auf den Scan anwenden (entfernt flüchtige Messpunkte)", "对扫描应用密度过滤（去除瞬时回波）"),
    "Apply the source filters below to the reconstruction": ("Die folgenden Quellfilter auf die Rekonstruktion anwenden", "对重建应用下面的源过滤器"),
    "Below this share of inliers the result is invalid": ("Unter diesem Inlier-Anteil ist das Ergebnis ungültig", "内点比例低于此值时结果无效"),
    "Both clouds are downsampled to this for the fine stage": ("Beide Wolken werden für die Feinstufe darauf ausgedünnt", "精配准阶段两个点云都降采样到此尺寸"),
    "Cell size of the voxel-hash density filter on the source (paper: 0.2 m)":
        ("Zellgröße des Voxel-Hash-Dichtefilters der Quelle (Paper: 0,2 m)", "源的体素哈希密度过滤单元大小（论文：0.2 米）"),
    "Estimate a scale too (for reconstructions of unknown scale)": ("Auch einen Maßstab schätzen (für Rekonstruktionen unbekannten Maßstabs)", "同时估计尺度（用于尺度未知的重建）"),
    "FGR: final scale of the Geman-McClure kernel": ("FGR: Endmaßstab des Geman-McClure-Kerns", "FGR：Geman-McClure 核的最终尺度"),
    "Fewer clique members than this: the coarse result is invalid": ("Weniger Cliquenmitglieder als dies: das Grobergebnis ist ungültig", "团成员少于此数：粗配准结果无效"),
    "Fine stage iterations at most (paper: 300)": ("Höchstzahl Iterationen der Feinstufe (Paper: 300)", "精配准阶段最多迭代次数（论文：300）"),
    "Fine stage: pairs farther apart than this are ignored (paper: 0.2 m)":
        ("Feinstufe: weiter entfernte Paare werden nicht beachtet (Paper: 0,2 m)", "精配准阶段：距离超过此值的点对被忽略（论文：0.2 米）"),
    "Keep a scan point when its cell holds at least this many (paper: 3)":
        ("Einen Scanpunkt behalten, wenn seine Zelle mindestens so viele enthält (Paper: 3)", "单元内点数至少为此值时保留扫描点（论文：3）"),
    "Keep a source point when its cell holds at least this many (paper: 3; 1 = off)":
        ("Einen Quellpunkt behalten, wenn seine Zelle mindestens so viele enthält (Paper: 3; 1 = aus)", "单元内点数至少为此值时保留源点（论文：3；1 = 关闭）"),
    "Keep at most this many correspondences, the best by descriptor distance":
        ("Höchstens so viele Korrespondenzen behalten, die besten nach Deskriptorabstand", "最多保留这么多对应，按描述子距离取最佳"),
    "Keep source points within this distance of the crop centre (paper: 10 m)":
        ("Quellpunkte innerhalb dieses Abstands vom Zuschnittzentrum behalten (Paper: 10 m)", "保留距裁剪中心在此距离以内的源点（论文：10 米）"),
    "Keep splats at least this opaque (0 = off)": ("Splats mit mindestens dieser Deckkraft behalten (0 = aus)", "保留不透明度至少为此值的泼溅（0 = 关闭）"),
    "Keypoints per cloud at most: a larger room is downsampled more coarsely for features (0 = no limit)":
        ("Höchstzahl Schlüsselpunkte je Wolke: ein größerer Raum wird für die Merkmale gröber ausgedünnt (0 = keine Grenze)",
         "每个点云最多关键点数：较大的房间在计算特征时降采样得更粗（0 = 不限）"),
    "RANSAC correspondence distance (paper: 0.25 m)": ("RANSAC-Korrespondenzabstand (Paper: 0,25 m)", "RANSAC 对应距离（论文：0.25 米）"),
    "RANSAC iterations (paper: 200; robust preset 100 000)": ("RANSAC-Iterationen (Paper: 200; Voreinstellung robust: 100 000)", "RANSAC 迭代次数（论文：200；鲁棒预设 100 000）"),
    "RANSAC random seed (same seed, same result)": ("RANSAC-Startwert (gleicher Startwert, gleiches Ergebnis)", "RANSAC 随机种子（相同种子，相同结果）"),
    "RANSAC: sampled points at least this far apart (paper: 0.05 m)":
        ("RANSAC: Stichprobenpunkte mindestens so weit auseinander (Paper: 0,05 m)", "RANSAC：采样点之间至少相距此距离（论文：0.05 米）"),
    "Radius of the FPFH descriptors (paper: 0.8 m)": ("Radius der FPFH-Deskriptoren (Paper: 0,8 m)", "FPFH 描述子半径（论文：0.8 米）"),
    "Radius of the normal estimation (paper: 0.4 m)": ("Radius der Normalenschätzung (Paper: 0,4 m)", "法线估计半径（论文：0.4 米）"),
    "TLS-clique noise bound β: the largest error of an inlier correspondence (paper: 0.1 m)":
        ("Rauschgrenze β von TLS-Clique: der größte Fehler einer Inlier-Korrespondenz (Paper: 0,1 m)", "TLS-clique 噪声界限 β：内点对应的最大误差（论文：0.1 米）"),
    "Time budget of the exact maximum-clique search; the heuristic clique otherwise":
        ("Zeitbudget der exakten Suche nach der größten Clique; sonst die heuristische Clique", "精确最大团搜索的时间上限；超时则用启发式团"),
    "TurboClique: a match within this of a hypothesis is an inlier": ("TurboClique: eine Zuordnung innerhalb dieses Abstands zu einer Hypothese ist ein Inlier", "TurboClique：与假设相距在此以内的匹配为内点"),
    "TurboClique: pivot edges by second-order compatibility": ("TurboClique: Pivot-Kanten nach Verträglichkeit zweiter Ordnung", "TurboClique：按二阶相容性选取的枢轴边数"),
    "TurboClique: two matches are compatible when their lengths differ by less than this":
        ("TurboClique: zwei Zuordnungen sind verträglich, wenn ihre Längen um weniger als dies abweichen", "TurboClique：两个匹配的长度相差小于此值时相容"),
    "VGICP voxel size (paper: 0.3 m)": ("VGICP-Voxelgröße (Paper: 0,3 m)", "VGICP 体素大小（论文：0.3 米）"),
    "Verdict: also try the placement turned by each symmetry of a box-like room, and take one that fits clearly better (1 = on)":
        ("Urteil: auch die um jede Symmetrie eines quaderförmigen Raums gedrehte Lage prüfen und eine deutlich besser passende nehmen (1 = an)",
         "判定：也尝试按盒状房间的每种对称旋转后的位姿，并采用明显更吻合的一个（1 = 开启）"),
    "Verdict: how far the check for a better place shifts the result, each way":
        ("Urteil: wie weit die Suche nach einer besseren Stelle das Ergebnis verschiebt, in jede Richtung", "判定：寻找更好位置时结果在每个方向上平移多远"),
    "Voxel size both clouds are downsampled to for features (paper: 0.1 m)":
        ("Voxelgröße, auf die beide Wolken für die Merkmale ausgedünnt werden (Paper: 0,1 m)", "计算特征时两个点云降采样的体素大小（论文：0.1 米）"),
    "When mutual matching keeps fewer than this, every forward match is kept (sparse clouds)":
        ("Behält die gegenseitige Zuordnung weniger als dies, wird jede Vorwärtszuordnung behalten (dünne Wolken)", "互为最近匹配少于此数时保留所有正向匹配（稀疏点云）"),
    "When the coarse stage finds too small a consistent set among the mutual matches, run it again on every forward match":
        ("Findet die Grobstufe unter den gegenseitigen Zuordnungen eine zu kleine stimmige Menge, läuft sie erneut auf jeder Vorwärtszuordnung",
         "粗配准在互为最近的匹配中找到的一致集合太小时，用所有正向匹配再运行一次"),
    # The registration report (core/src/report/registration_report.cpp, through ReportLanguage)
    "The settings of the stages that ran (%1); the others' are in the result document.":
        ("Die Einstellungen der ausgeführten Stufen (%1); die übrigen stehen im Ergebnisdokument.", "已运行阶段的设置（%1）；其余的见结果文档。"),
    "%1 % of the source within %2 cm of the scan, inlier RMSE %3 cm":
        ("%1 % der Quelle innerhalb von %2 cm zum Scan, Inlier-RMSE %3 cm", "%1% 的源点距扫描 %2 厘米以内，内点 RMSE %3 厘米"),
    "%1 %2, up %3": ("%1 %2, oben %3", "%1 %2，向上 %3"),
    "%1 source (%2 after filters), %3 target (%4 after filters)":
        ("%1 Quelle (%2 nach den Filtern), %3 Ziel (%4 nach den Filtern)", "源 %1（过滤后 %2），目标 %3（过滤后 %4）"),
    "; max clique %1 (exact)": ("; größte Clique %1 (exakt)", "；最大团 %1（精确）"),
    "; max clique %1 (the exact search hit its time budget: the best found)":
        ("; größte Clique %1 (die exakte Suche erreichte ihr Zeitbudget: die beste gefundene)", "；最大团 %1（精确搜索达到时间上限：已找到的最佳）"),
    "Distance of each source point to the scan": ("Abstand jedes Quellpunkts zum Scan", "每个源点到扫描的距离"),
    "Doubtful: the pose may be wrong": ("Zweifelhaft: die Lage kann falsch sein", "存疑：位姿可能有误"),
    "Fine stage: cost and inliers per iteration": ("Feinstufe: Kosten und Inlier je Iteration", "精配准阶段：每次迭代的代价和内点"),
    "Fine stage: cost": ("Feinstufe: Kosten", "精配准阶段：代价"),
    "Fine stage: inliers": ("Feinstufe: Inlier", "精配准阶段：内点"),
    "Inputs": ("Eingaben", "输入"),
    "Methods: coarse %1, fine %2; %3 correspondences, %4 coarse inliers%5.":
        ("Verfahren: grob %1, fein %2; %3 Korrespondenzen, %4 grobe Inlier%5.", "方法：粗配准 %1，精配准 %2；%3 个对应，%4 个粗配准内点%5。"),
    "No fine stage ran.": ("Es lief keine Feinstufe.", "未运行精配准阶段。"),
    "Note: %1": ("Hinweis: %1", "注意：%1"),
    "Overlay: the registered source in orange, see-through, over the scan in blue; where they coincide the two mix":
        ("Überlagerung: die registrierte Quelle in Orange, durchscheinend, über dem Scan in Blau; wo sie sich decken, mischen sich beide",
         "叠加：已配准的源以半透明橙色显示在蓝色扫描之上；两者重合处颜色混合"),
    "Points": ("Punkte", "点数"),
    "Quaternion (w, x, y, z) %1; translation %2 m": ("Quaternion (w, x, y, z) %1; Verschiebung %2 m", "四元数 (w, x, y, z) %1；平移 %2 米"),
    "Registered": ("Registriert", "已配准"),
    "Registered, with doubts": ("Registriert, mit Zweifeln", "已配准，但存疑"),
    "Registration failed": ("Registrierung fehlgeschlagen", "配准失败"),
    "Registration report": ("Registrierungsbericht", "配准报告"),
    "Residual histogram (dashed: %1 cm); the last bar holds %2 cm and beyond":
        ("Residuenhistogramm (gestrichelt: %1 cm); der letzte Balken enthält %2 cm und mehr", "残差直方图（虚线：%1 厘米）；最后一栏包含 %2 厘米及以上"),
    "Residual histogram; the last bar holds %1 cm and beyond":
        ("Residuenhistogramm; der letzte Balken enthält %1 cm und mehr", "残差直方图；最后一栏包含 %1 厘米及以上"),
    "Residual map: each source point by its distance to the nearest scan point (the scan in grey), on the scale below":
        ("Residuenkarte: jeder Quellpunkt nach seinem Abstand zum nächsten Scanpunkt (der Scan in Grau), auf der Skala darunter",
         "残差图：每个源点按其到最近扫描点的距离着色（扫描为灰色），色标见下方"),
    "Residuals and convergence": ("Residuen und Konvergenz", "残差与收敛"),
    "Residuals: %1 % within 1 cm, %2 % within 2 cm, %3 % within 5 cm; median %4 cm":
        ("Residuen: %1 % innerhalb 1 cm, %2 % innerhalb 2 cm, %3 % innerhalb 5 cm; Median %4 cm",
         "残差：%1% 在 1 厘米以内，%2% 在 2 厘米以内，%3% 在 5 厘米以内；中位数 %4 厘米"),
    "Time:%1": ("Zeit:%1", "时间：%1"),
    "Transform (source to target, metres)": ("Transformation (Quelle zum Ziel, Meter)", "变换（源到目标，米）"),
    "auto (the median ρ)": ("automatisch (der Median von ρ)", "自动（ρ 的中位数）"),
    "auto (the median ρ: %1 used)": ("automatisch (der Median von ρ: %1 verwendet)", "自动（ρ 的中位数：使用 %1）"),
    "cost": ("Kosten", "代价"),
    "distance to the nearest scan point, cm": ("Abstand zum nächsten Scanpunkt, cm", "到最近扫描点的距离（厘米）"),
    "inliers": ("Inlier", "内点"),
    "iteration": ("Iteration", "迭代"),
    "methods not recorded": ("Verfahren nicht aufgezeichnet", "未记录方法"),
    "no overlay or residual-map picture: %1": ("kein Überlagerungs- oder Residuenbild: %1", "没有叠加图或残差图：%1"),
    "read as %1, up %2 (%3)": ("gelesen als %1, oben %2 (%3)", "读取为 %1，向上 %2（%3）"),
    "the source or target file is not available: no pictures and no residual map":
        ("die Quell- oder Zieldatei ist nicht verfügbar: keine Bilder und keine Residuenkarte", "源文件或目标文件不可用：没有图片，也没有残差图"),
    "the viewpoints (COLMAP cameras.txt and images.txt, a TUM trajectory, or the headset's viewpoints)":
        ("die Blickpunkte (COLMAP cameras.txt und images.txt, eine TUM-Trajektorie oder die Blickpunkte des Headsets)",
         "视点（COLMAP cameras.txt 和 images.txt、TUM 轨迹或头显的视点）"),
    "the markers' camera (the headset's viewpoints bring their own)":
        ("die Kamera der Marker (die Blickpunkte des Headsets bringen ihre eigene mit)", "标记的相机（头显的视点自带相机）"),
    "Or the headset's viewpoints": ("Oder die Blickpunkte des Headsets", "或头显的视点"),
    "Images of the views (the headset's screenshots)": ("Bilder der Ansichten (die Screenshots des Headsets)", "视图的图像（头显的截图）"),
    "ArUco markers": ("ArUco-Marker", "ArUco 标记"),
    "Marker camera": ("Markerkamera", "标记相机"),
    "Measure the registration error at the markers": ("Den Registrierungsfehler an den Markern messen", "在标记处测量配准误差"),
    "viewpoints.json (mrcompare-xr's viewpoint button)": ("viewpoints.json (Blickpunkt-Taste von mrcompare-xr)", "viewpoints.json（mrcompare-xr 的视点按钮）"),
    "Capture evaluation &viewpoint": ("Auswertungs&blickpunkt aufnehmen", "采集评估视点(&V)"),
    "Record the headset's view for the objective evaluation and show the room alone for a moment: take the headset's screenshot then (the right grip does the same)":
        ("Die Ansicht des Headsets für die objektive Auswertung aufnehmen und kurz nur den Raum zeigen: dann den Screenshot des "
         "Headsets aufnehmen (der rechte Griff tut dasselbe)",
         "记录头显的视图用于客观评估，并短暂只显示房间：此时用头显截图（右手握持键效果相同）"),
    "Headset: %1: the room alone for a moment - take the headset's screenshot now":
        ("Headset: %1: kurz nur der Raum - jetzt den Screenshot des Headsets aufnehmen", "头显：%1：短暂只显示房间 - 现在用头显截图"),
    "Headset: %1 recorded in %2": ("Headset: %1 in %2 gespeichert", "头显：%1 已记录到 %2"),
    "Headset: %1 recorded, but the head moved %L2 cm during it: take it again":
        ("Headset: %1 gespeichert, aber der Kopf bewegte sich dabei um %L2 cm: bitte wiederholen", "头显：%1 已记录，但期间头部移动了 %L2 厘米：请重新采集"),

    "Marker dictionary": ("Markerwörterbuch", "标记字典"),
    "Evaluate": ("Auswerten", "评估"),
    "Close": ("Schließen", "关闭"),
    "&Evaluate against images of the room...": ("Mit Bildern des Raums &auswerten...", "与房间图像对比评估(&E)..."),
    "Study report": ("Studienbericht", "研究报告"),
    "PDF (*.pdf)": ("PDF (*.pdf)", "PDF (*.pdf)"),
    "No report was written: %1": ("Es wurde kein Bericht geschrieben: %1", "未写入报告：%1"),
    "Report written: %1 (%2 of %3 models fitted%4; the page and its figures: %5)":
        ("Bericht geschrieben: %1 (%2 von %3 Modellen angepasst%4; die Seite und ihre Abbildungen: %5)",
         "报告已写入：%1（%3 个模型中拟合了 %2 个%4；页面及其图：%5）"),
    ", simulated data": (", simulierte Daten", "，模拟数据"),
    "Writing the study report...": ("Der Studienbericht wird geschrieben...", "正在写入研究报告..."),
    "Plan": ("Plan", "计划"),
    "Experimenter console": ("Versuchsleiterkonsole", "实验员控制台"),
    "The study was not opened: %1": ("Die Studie wurde nicht geöffnet: %1", "未打开研究：%1"),
    "Opened %1: %2 participants, %3 answers so far": ("%1 geöffnet: %2 Teilnehmende, bisher %3 Antworten", "已打开 %1：%2 名参与者，目前 %3 个回答"),
    "The study was not made: %1": ("Die Studie wurde nicht angelegt: %1", "未创建研究：%1"),
    "The plan was not changed: %1": ("Der Plan wurde nicht geändert: %1", "计划未更改：%1"),
    "The plan is changed: %1 participants": ("Der Plan ist geändert: %1 Teilnehmende", "计划已更改：%1 名参与者"),
    "Exported %1 CSV files to %2": ("%1 CSV-Dateien nach %2 exportiert", "已将 %1 个 CSV 文件导出到 %2"),
    "Nothing was exported: %1": ("Nichts wurde exportiert: %1", "未导出任何内容：%1"),
    "Measuring the clouds' scale": ("Maßstab der Punktwolken wird gemessen", "正在测量点云尺度"),
    "auto: the paper's settings scaled to the data (a room keeps them); paper-realworld: the paper's settings for headset scans, never scaled; paper-replica: simulated scans; fast: coarser voxels; robust: larger noise bound and budgets": (
        "auto: die Einstellungen des Papers, an die Daten angepasst (ein Raum behält sie); paper-realworld: die Einstellungen des Papers für Headset-Scans, nie skaliert; paper-replica: simulierte Scans; fast: gröbere Voxel; robust: größere Rauschgrenze und Budgets",
        "auto：按数据缩放的论文设置（房间保持原值）；paper-realworld：论文针对头显扫描的设置，从不缩放；paper-replica：模拟扫描；fast：更粗的体素；robust：更大的噪声界限和预算"),
    "Keep these lengths": ("Diese Längen behalten", "保留这些长度"),
    "Put the selected run's lengths into the parameters, where they stay as set: later runs no longer scale them": (
        "Die Längen des gewählten Laufs in die Parameter übernehmen, wo sie fest bleiben: spätere Läufe skalieren sie nicht mehr",
        "将所选运行的长度写入参数并固定：之后的运行不再缩放它们"),
    "Attempt %1 (%2): %3, fitness %L4 %%5": ("Versuch %1 (%2): %3, Fitness %L4 %%5", "尝试 %1（%2）：%3，拟合度 %L4 %%5"),
    " — the result": (" — das Ergebnis", " — 即结果"),
    "Scale: %1\nLengths used: voxel %L2 m, normals %L3 m, FPFH %L4 m, noise bound %L5 m, fine voxel %L6 m, fitness within %L7 m": (
        "Maßstab: %1\nVerwendete Längen: Voxel %L2 m, Normalen %L3 m, FPFH %L4 m, Rauschgrenze %L5 m, Feinvoxel %L6 m, Fitness innerhalb %L7 m",
        "尺度：%1\n使用的长度：体素 %L2 m，法线 %L3 m，FPFH %L4 m，噪声界限 %L5 m，精配准体素 %L6 m，拟合距离 %L7 m"),
    "as set": ("wie eingestellt", "按设置"),
    "The lengths of run %1 are kept: %2": ("Die Längen von Lauf %1 werden behalten: %2", "已保留运行 %1 的长度：%2"),
    # The engine's messages (mrc/util/message.h): a verdict's reasons, up-axis reasons, readers' warnings.
    "%1: the file states no unit and spans %2 units: taken as millimetres (set %3 to override)":
        ("%1: Die Datei nennt keine Einheit und umfasst %2 Einheiten: als Millimeter gelesen (%3 ändert das)",
         "%1：文件未说明单位，跨度为 %2 个单位：按毫米读取（可用%3更改）"),
    "%1: texture '%2' could not be read; the material is shown untextured":
        ("%1: Textur „%2“ konnte nicht gelesen werden; das Material wird ohne Textur gezeigt", "%1：无法读取纹理“%2”；材质将不带纹理显示"),
    "%1: skipped %2 faces that are not triangles": ("%1: %2 Flächen übersprungen, die keine Dreiecke sind", "%1：跳过了 %2 个非三角形的面"),
    "%1: dropped %2 faces with NaN or infinite vertices":
        ("%1: %2 Flächen mit NaN- oder unendlichen Eckpunkten verworfen", "%1：丢弃了 %2 个含 NaN 或无穷大顶点的面"),
    "%1: material library not found; materials use the default grey":
        ("%1: Materialbibliothek nicht gefunden; Materialien erscheinen im Standardgrau", "%1：未找到材质库；材质使用默认灰色"),
    "%1: texture '%2' could not be read": ("%1: Textur „%2“ konnte nicht gelesen werden", "%1：无法读取纹理“%2”"),
    "%1: skipped %2 faces with missing or out-of-range references":
        ("%1: %2 Flächen mit fehlenden oder ungültigen Verweisen übersprungen", "%1：跳过了 %2 个引用缺失或越界的面"),
    "%1: skipped %2 degenerate triangles": ("%1: %2 entartete Dreiecke übersprungen", "%1：跳过了 %2 个退化三角形"),
    "%1: ignored vertex properties: %2": ("%1: ignorierte Vertex-Eigenschaften: %2", "%1：忽略的顶点属性：%2"),
    "%1: splat %2: dropped %3 splats with NaN or infinite values (this is the first)":
        ("%1: Splat %2: %3 Splats mit NaN- oder unendlichen Werten verworfen (dies ist der erste)",
         "%1：高斯点 %2：丢弃了 %3 个含 NaN 或无穷大值的高斯点（这是第一个）"),
    "%1: splat %2: %3 splats had a zero rotation quaternion, replaced by identity (this is the first)":
        ("%1: Splat %2: %3 Splats hatten ein Null-Rotationsquaternion, durch die Identität ersetzt (dies ist der erste)",
         "%1：高斯点 %2：%3 个高斯点的旋转四元数为零，已替换为单位四元数（这是第一个）"),
    "%1: %2 %3: dropped %4 points with NaN or infinite coordinates (this is the first)":
        ("%1: %2 %3: %4 Punkte mit NaN- oder unendlichen Koordinaten verworfen (dies ist der erste)",
         "%1：%2 %3：丢弃了 %4 个含 NaN 或无穷大坐标的点（这是第一个）"),
    "%1: %2 quaternions had an invalid tag (identity used)":
        ("%1: %2 Quaternionen hatten eine ungültige Kennung (Identität verwendet)", "%1：%2 个四元数的标记无效（已使用单位四元数）"),
    "%1: header says %2 splats, sections hold %3": ("%1: Der Kopf nennt %2 Splats, die Abschnitte enthalten %3", "%1：文件头称有 %2 个高斯点，各段共含 %3 个"),
    "%1: SH degree 4 is kept only up to degree 3": ("%1: SH-Grad 4 wird nur bis Grad 3 behalten", "%1：4 阶球谐仅保留到 3 阶"),
    "%1: %2 bytes after the splat data ignored (extension records)":
        ("%1: %2 Bytes nach den Splat-Daten ignoriert (Erweiterungsdatensätze)", "%1：忽略了高斯点数据之后的 %2 字节（扩展记录）"),
    "%1: %2 bytes after the splat data ignored": ("%1: %2 Bytes nach den Splat-Daten ignoriert", "%1：忽略了高斯点数据之后的 %2 字节"),
    "%1: byte %2: SPZ extension %3 (%4 bytes) not interpreted":
        ("%1: Byte %2: SPZ-Erweiterung %3 (%4 Bytes) nicht ausgewertet", "%1：字节 %2：未解析 SPZ 扩展 %3（%4 字节）"),
    "%1: byte %2: extra stream %3 ignored": ("%1: Byte %2: zusätzlicher Datenstrom %3 ignoriert", "%1：字节 %2：忽略了额外的数据流 %3"),
    "%1: %2 trailing bytes ignored": ("%1: %2 überzählige Bytes am Ende ignoriert", "%1：忽略了末尾多余的 %2 字节"),
    "%1: dropped %2 points with NaN or infinite coordinates":
        ("%1: %2 Punkte mit NaN- oder unendlichen Koordinaten verworfen", "%1：丢弃了 %2 个含 NaN 或无穷大坐标的点"),
    "%1: up axis %2, %3": ("%1: Hochachse %2, %3", "%1：向上轴 %2，%3"),
    "guessed from the shape: %1 m along %2 against %3 m and %4 m (a room lies flat); %5 keeps the file's axes":
        ("aus der Form geschätzt: %1 m entlang %2 gegenüber %3 m und %4 m (ein Raum liegt flach); %5 behält die Achsen der Datei",
         "根据形状推测：沿 %2 为 %1 米，另两边为 %3 米和 %4 米（房间是平躺的）；%5 可保留文件的坐标轴"),
    "guessed from the normals: %1 % face a viewer looking along +z, as in a depth camera's frame (x right, y down, z forward); %2 keeps the file's axes":
        ("aus den Normalen geschätzt: %1 % zeigen zu einem Betrachter, der entlang +z blickt, wie im Koordinatensystem einer Tiefenkamera (x rechts, y unten, z vorne); %2 behält die Achsen der Datei",
         "根据法线推测：%1 % 朝向沿 +z 观察的视点，与深度相机坐标系一致（x 向右，y 向下，z 向前）；%2 可保留文件的坐标轴"),
    "as chosen (up=%1)": ("wie gewählt (up=%1)", "按所选（up=%1）"),
    "the file states %1": ("die Datei nennt %1", "文件声明为 %1"),
    "3DGS in COLMAP's camera axes (RDF): y points down": ("3DGS in den Kameraachsen von COLMAP (RDF): y zeigt nach unten", "COLMAP 相机坐标轴下的 3DGS（RDF）：y 朝下"),
    "the format's axes (%1): y points up": ("die Achsen des Formats (%1): y zeigt nach oben", "格式的坐标轴（%1）：y 朝上"),
    "no statement: +y, as the world": ("keine Angabe: +y, wie die Welt", "无声明：+y，与世界坐标一致"),
    "%1 (the format's convention says %2)": ("%1 (die Konvention des Formats nennt %2)", "%1（格式约定为 %2）"),
    "the format's convention: %1": ("die Konvention des Formats: %1", "格式约定：%1"),
    "cancelled": ("abgebrochen", "已取消"),
    "%1: %2 inliers: the coarse stage is unreliable": ("%1: %2 Inlier: die Grobregistrierung ist unzuverlässig", "%1：%2 个内点：粗配准不可靠"),
    "%1: at least 3 correspondences are needed": ("%1: mindestens 3 Korrespondenzen sind nötig", "%1：至少需要 3 个对应点"),
    "%1: no compatible pair of correspondences": ("%1: kein verträgliches Paar von Korrespondenzen", "%1：没有相容的对应点对"),
    "fine stage needs at least 3 points on each side": ("die Feinregistrierung braucht mindestens 3 Punkte auf jeder Seite", "精配准每侧至少需要 3 个点"),
    "fine stage lost its correspondences (%1 within %2 m)":
        ("die Feinregistrierung verlor ihre Korrespondenzen (%1 innerhalb von %2 m)", "精配准失去了对应点（%2 米内仅 %1 个）"),
    "did not converge in %1 iterations (the result may still be good: see the fitness)":
        ("nicht in %1 Iterationen konvergiert (das Ergebnis kann trotzdem gut sein: siehe die Fitness)", "%1 次迭代内未收敛（结果仍可能良好：请看拟合度）"),
    "(%1, %2, %3)": ("(%1; %2; %3)", "(%1, %2, %3)"),
    "better, though not clearly": ("besser, wenn auch nicht deutlich", "更好，但不明显"),
    "nearly as well": ("fast ebenso gut", "几乎同样好"),
    "the density filter (cells of %1 m, 3 points) removed most points, as it does on sparse scans: %2":
        ("der Dichtefilter (Zellen von %1 m, 3 Punkte) entfernte die meisten Punkte, wie bei dünnen Scans: %2",
         "密度过滤器（%1 米单元，3 个点）移除了大部分点，稀疏扫描常会如此：%2"),
    "a larger %1, or check that the files hold the clouds you meant":
        ("ein größerer %1, oder prüfen, ob die Dateien die gemeinten Punktwolken enthalten", "更大的%1，或检查文件是否包含您想要的点云"),
    "the fine stage alone needs a start near the truth: run with a coarse stage (%1), or place the source nearer first":
        ("die Feinregistrierung allein braucht einen Start nahe der Wahrheit: mit einer Grobregistrierung ausführen (%1) oder die Quelle zuerst näher platzieren",
         "仅精配准需要接近真值的初始位姿：请启用粗配准（%1），或先把源放得更近"),
    "if the clouds overlap only in part, fitness counts the whole source; placed near the truth by hand, the fine stage alone (%1) may still register it":
        ("wenn sich die Wolken nur teilweise überlappen, zählt die Fitness die ganze Quelle; von Hand nahe der Wahrheit platziert, kann die Feinregistrierung allein (%1) sie noch registrieren",
         "若点云仅部分重叠，拟合度按整个源计算；手动放到接近真值的位置后，仅精配准（%1）仍可能完成配准"),
    "few feature matches; a larger voxel (%1), or %2": ("wenige Merkmalsübereinstimmungen; ein größeres Voxel (%1) oder %2", "特征匹配很少；更大的体素（%1），或%2"),
    "%1 or %2, %3, or %4 (which tries these); if the clouds overlap only in part, fitness counts the whole source":
        ("%1 oder %2, %3 oder %4 (das diese versucht); wenn sich die Wolken nur teilweise überlappen, zählt die Fitness die ganze Quelle",
         "%1 或 %2、%3，或%4（会逐一尝试这些）；若点云仅部分重叠，拟合度按整个源计算"),
    "try: %1": ("Vorschlag: %1", "建议：%1"),
    "twice the scale (voxel %1 m)": ("doppelter Maßstab (Voxel %1 m)", "两倍尺度（体素 %1 米）"),
    "half the scale (voxel %1 m)": ("halber Maßstab (Voxel %1 m)", "一半尺度（体素 %1 米）"),
    "coarse stage %1": ("Grobregistrierung %1", "粗配准 %1"),
    "as asked": ("wie angefordert", "按要求"),
    "%1 attempts, none valid": ("%1 Versuche, keiner gültig", "%1 次尝试，均无效"),
    "%1 attempts, none valid; %2": ("%1 Versuche, keiner gültig; %2", "%1 次尝试，均无效；%2"),
    "after filtering, %1 source and %2 target points remain: too few to register":
        ("nach dem Filtern bleiben %1 Quell- und %2 Zielpunkte: zu wenige zum Registrieren", "过滤后剩余 %1 个源点和 %2 个目标点：太少，无法配准"),
    "fine: %1": ("fein: %1", "精配准：%1"),
    "turned: the registration's placement fitted %1%; turned %2° about the target's %3 axis%4 it fits %5%, and that placement is the result":
        ("gedreht: die Platzierung der Registrierung passte zu %1 %; um %2° um die Achse %3 des Ziels gedreht%4 passt sie zu %5 %, und diese Platzierung ist das Ergebnis",
         "已旋转：配准的位姿拟合度为 %1%；绕目标的 %3 轴旋转 %2°%4后拟合度为 %5%，该位姿即为结果"),
    " (the last of its turns)": (" (die letzte ihrer Drehungen)", "（其最后一次旋转）"),
    "only %1% of the source lies within %2 mm of the target (%3% required)":
        ("nur %1 % der Quelle liegen innerhalb von %2 mm des Ziels (%3 % verlangt)", "仅 %1% 的源点位于目标 %2 毫米以内（要求 %3%）"),
    "alike turned: turned %1° about the target's %2 axis the placement fits %3 (%4% against the result's %5%), so the fit cannot tell which is right (the object looks alike turned); check it against a view of the room":
        ("gedreht ähnlich: um %1° um die Achse %2 des Ziels gedreht passt die Platzierung %3 (%4 % gegenüber %5 % des Ergebnisses), daher kann die Anpassung nicht entscheiden, welche richtig ist (das Objekt sieht gedreht gleich aus); mit einer Ansicht des Raums prüfen",
         "旋转后相似：绕目标的 %2 轴旋转 %1° 后位姿拟合得%3（%4%，结果为 %5%），因此拟合无法判断哪个正确（物体旋转后看起来相似）；请对照房间的视图检查"),
    "shifted: the registration's placement fitted %1%; moved by %2 m it fits %3%, and that placement is the result":
        ("verschoben: die Platzierung der Registrierung passte zu %1 %; um %2 m verschoben passt sie zu %3 %, und diese Platzierung ist das Ergebnis",
         "已平移：配准的位姿拟合度为 %1%；平移 %2 米后拟合度为 %3%，该位姿即为结果"),
    "alike shifted: moved by %1 m the placement fits %2 (%3% against the result's %4%), so the fit cannot tell which is right; check it against a view of the room":
        ("verschoben ähnlich: um %1 m verschoben passt die Platzierung %2 (%3 % gegenüber %4 % des Ergebnisses), daher kann die Anpassung nicht entscheiden, welche richtig ist; mit einer Ansicht des Raums prüfen",
         "平移后相似：平移 %1 米后位姿拟合得%2（%3%，结果为 %4%），因此拟合无法判断哪个正确；请对照房间的视图检查"),
    "the %1 axis": ("der %1-Achse", "%1 轴"),
    "doubtful: moved %1 m along %2 it would lie on the target %3% instead of %4%: the pose may have slid and stopped short":
        ("zweifelhaft: um %1 m entlang %2 verschoben läge sie zu %3 % statt %4 % auf dem Ziel: die Pose ist womöglich gerutscht und zu früh stehen geblieben",
         "存疑：沿 %2 移动 %1 米后，位于目标上的比例将是 %3% 而非 %4%：位姿可能滑动后停在了半途"),
    "doubtful: the geometry barely holds the pose along %1 (%2% of the source faces that way): it may have slid along it (a corridor, a single wall, a floor)":
        ("zweifelhaft: die Geometrie hält die Pose entlang %1 kaum (%2 % der Quelle zeigen in diese Richtung): sie ist womöglich entlang gerutscht (ein Flur, eine einzelne Wand, ein Boden)",
         "存疑：几何几乎无法沿 %1 约束位姿（%2% 的源朝向该方向）：位姿可能沿其滑动（走廊、单面墙、地面）"),
    "doubtful: the surfaces facing %1 lie off the target (%2% of the source faces that way, %3% of it on the target): the pose may have slid along them":
        ("zweifelhaft: die Flächen in Richtung %1 liegen neben dem Ziel (%2 % der Quelle zeigen in diese Richtung, %3 % davon auf dem Ziel): die Pose ist womöglich an ihnen entlang gerutscht",
         "存疑：朝向 %1 的表面偏离目标（%2% 的源朝向该方向，其中 %3% 位于目标上）：位姿可能沿它们滑动"),
    "doubtful: along %1 the inliers keep %2% of what the source's surfaces offer, while %3% of the source lies on the target: the surfaces facing that way lie off it, as after a slide":
        ("zweifelhaft: entlang %1 behalten die Inlier %2 % dessen, was die Flächen der Quelle bieten, während %3 % der Quelle auf dem Ziel liegen: die Flächen in diese Richtung liegen daneben, wie nach einem Rutschen",
         "存疑：沿 %1 内点仅保留了源表面所提供约束的 %2%，而 %3% 的源位于目标上：朝向该方向的表面偏离目标，如同滑动之后"),
    "%1 correspondences: at least 3 are needed": ("%1 Korrespondenzen: mindestens 3 sind nötig", "%1 个对应点：至少需要 3 个"),
    "max clique of %1: no consistent correspondences": ("größte Clique %1: keine konsistenten Korrespondenzen", "最大团为 %1：没有一致的对应点"),
    "max clique of %1 and %2 inliers: the coarse stage is unreliable":
        ("größte Clique %1 und %2 Inlier: die Grobregistrierung ist unzuverlässig", "最大团为 %1，内点 %2 个：粗配准不可靠"),
    "the clique search hit its time budget with a small clique (%1); a larger consistent set may exist":
        ("die Cliquensuche erreichte ihr Zeitbudget mit einer kleinen Clique (%1); eine größere konsistente Menge kann existieren",
         "团搜索在时间预算用尽时只找到小团（%1）；可能存在更大的一致集合"),
    # How the registration chose its lengths (context "Scale").
    "%1 mm": ("%1 mm", "%1 毫米"),
    "%1 m": ("%1 m", "%1 米"),
    "as the paper's": ("wie im Paper", "与论文相同"),
    "the paper's × %1": ("die des Papers × %1", "论文的 × %1"),
    "the paper's / %1": ("die des Papers / %1", "论文的 / %1"),
    "voxel %1 set: the other lengths × %2": ("Voxel %1 gesetzt: die anderen Längen × %2", "已设定体素 %1：其他长度 × %2"),
    "fixed: voxel %1 as the preset gives it": ("fest: Voxel %1, wie die Voreinstellung ihn vorgibt", "固定：体素 %1，按预设给定"),
    "voxel %1 (%2), radii and distances %3 (set by the spacing)":
        ("Voxel %1 (%2), Radien und Abstände %3 (durch den Punktabstand bestimmt)", "体素 %1（%2），半径和距离 %3（由点间距决定）"),
    "voxel %1 (%2), radii and distances %3 (set by the thickness)":
        ("Voxel %1 (%2), Radien und Abstände %3 (durch die Dicke bestimmt)", "体素 %1（%2），半径和距离 %3（由厚度决定）"),
    "auto: median spacing %1 / %2, thickness %3 / %4, noise %5 / %6 (source / scan) → %7":
        ("auto: Median-Punktabstand %1 / %2, Dicke %3 / %4, Rauschen %5 / %6 (Quelle / Scan) → %7",
         "自动：中位点间距 %1 / %2，厚度 %3 / %4，噪声 %5 / %6（源 / 扫描）→ %7"),
    "%1, fine stage GICP (sparse points)": ("%1, Feinregistrierung GICP (dünne Punkte)", "%1，精配准使用 GICP（稀疏点）"),
    "%1, fitness within %2 (set by the noise)": ("%1, Fitness innerhalb von %2 (durch das Rauschen bestimmt)", "%1，拟合距离 %2（由噪声决定）"),
    # The toolbar's Undo and Redo (the step they take is their tooltip).
    "Undo": ("Rückgängig", "撤销"),
    "Redo": ("Wiederholen", "重做"),
    # The importers' read options (Properties > Import options).
    "Up": ("Hochachse", "向上轴"),
    "Units": ("Einheiten", "单位"),
    "Axes": ("Achsen", "坐标轴"),
    "Unity axes": ("Unity-Achsen", "Unity 坐标轴"),
    "Length unit of the file's coordinates: auto (what the file states; otherwise metres, or millimetres when the model is over 100 units across, with a warning), m, cm, mm, in or ft":
        ("Längeneinheit der Koordinaten der Datei: auto (was die Datei nennt; sonst Meter, oder Millimeter, wenn das Modell über 100 Einheiten misst, mit einer Warnung), m, cm, mm, in oder ft",
         "文件坐标的长度单位：auto（采用文件声明的单位；否则为米，若模型跨度超过 100 个单位则为毫米，并给出警告），m、cm、mm、in 或 ft"),
    "Axes the file's coordinates are in: auto (RUB for versions 3-4 as the specification says, RDF for older files), RUB or RDF; splats are converted to RDF":
        ("Achsen, in denen die Koordinaten der Datei stehen: auto (RUB für die Versionen 3-4, wie die Spezifikation sagt, RDF für ältere Dateien), RUB oder RDF; Splats werden nach RDF umgerechnet",
         "文件坐标所用的坐标轴：auto（按规范，版本 3-4 为 RUB，较旧文件为 RDF）、RUB 或 RDF；高斯点会转换为 RDF"),
    "The points are in Unity's left-handed axes (as the headset app writes them): negate z into the right-handed frame":
        ("Die Punkte stehen in Unitys linkshändigen Achsen (wie die Headset-App sie schreibt): z wird für das rechtshändige System negiert",
         "点位于 Unity 的左手坐标系中（头显应用即如此写入）：将 z 取反以转换到右手坐标系"),
    "The file's axis that points up: auto (what the file or its format states, else a guess from a room's shape, else +y), or +x, -x, +y, -y, +z, -z":
        ("Die Achse der Datei, die nach oben zeigt: auto (was die Datei oder ihr Format nennt, sonst eine Schätzung aus der Form eines Raums, sonst +y), oder +x, -x, +y, -y, +z, -z",
         "文件中朝上的坐标轴：auto（采用文件或其格式的声明，否则根据房间形状推测，再否则为 +y），或 +x、-x、+y、-y、+z、-z"),
}

# (context, source) -> (English, German, Simplified Chinese): texts whose studio English differs
# from the source. The engine's advice names command-line flags (context "Setting"); the studio
# names its own controls instead.
CONTEXT_PHRASES = {
    ("Setting", "--density off"): ("Density off under Target filters (the scan)", "Dichte aus unter Zielfilter (der Scan)",
                                   "关闭目标过滤器（扫描）下的密度"),
    ("Setting", "--radius"): ("crop radius (Parameters)", "Zuschnittradius (Parameter)", "裁剪半径（参数）"),
    ("Setting", "--coarse tls"): ("Coarse: TLS-clique", "Grob: TLS-clique", "粗配准：TLS-clique"),
    ("Setting", "--coarse ransac"): ("Coarse: RANSAC", "Grob: RANSAC", "粗配准：RANSAC"),
    ("Setting", "--retry"): ("a retry", "ein erneuter Versuch", "重试"),
    ("Setting", "--voxel %1"): ("Voxel %1 m", "Voxel %1 m", "体素 %1 米"),
    ("Setting", "--coarse none --initial FILE"): ("point pairs, then Refine from here", "Punktpaare, dann Von hier verfeinern",
                                                  "点对，然后“从此处精配准”"),
    ("Setting", "up=+y"): ("Up +y under Import options", "Hochachse +y unter Importoptionen", "导入选项中的向上轴 +y"),
    ("Setting", "the units option"): ("Units under Import options", "Einheiten unter Importoptionen", "导入选项中的单位"),
}

LANGUAGES = {"de": 0, "zh_CN": 1}


def fill(path: Path, language: str) -> int:
    tree = ET.parse(path)
    missing = 0
    messages = [(context.findtext("name"), m) for context in tree.iter("context") for m in context.iter("message")]
    for context, message in messages:
        source = message.findtext("source")
        translation = message.find("translation")
        if (context, source) in CONTEXT_PHRASES:
            entry = CONTEXT_PHRASES[(context, source)][{"en": 0, "de": 1, "zh_CN": 2}[language]]
        elif language == "en":
            # English plurals from the source itself: "%n iteration(s)" -> "%n iteration", "%n iterations".
            entry = source if message.get("numerus") != "yes" else (re.sub(r"\((e?s)\)", "", source), re.sub(r"\((e?s)\)", r"\1", source))
        elif source in PHRASES:
            entry = PHRASES[source][LANGUAGES[language]]
        else:
            print(f"{path}: no translation for {source!r}", file=sys.stderr)
            missing += 1
            continue
        translation.attrib.pop("type", None)
        if message.get("numerus") == "yes":
            for child in list(translation):
                translation.remove(child)
            forms = entry if isinstance(entry, tuple) else (entry,)
            for form in forms:
                ET.SubElement(translation, "numerusform").text = form
        else:
            translation.text = entry
    tree.write(path, encoding="utf-8", xml_declaration=True)
    return missing


if __name__ == "__main__":
    folder = Path(__file__).resolve().parent.parent / "translations"
    total = sum(fill(folder / f"mrcompare_{code}.ts", code) for code in ("en", "de", "zh_CN"))
    sys.exit(1 if total else 0)
