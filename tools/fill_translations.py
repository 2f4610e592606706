#!/usr/bin/env python3
"""Fills the studio's .ts files from the phrase book below (run after `update_translations`).

Translations live here, reviewed in one place, so that a new string added to the sources shows up
as missing in tests/gui's translation check until it is translated here too."""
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
    "%1 × %2 × %3 m": ("%1 × %2 × %3 m", "%1 × %2 × %3 米"),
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
    'RMS of the pairs %1 cm%2': ('RMS der Paare %1 cm%2', '点对均方根误差 %1 厘米%2'),
    ', scale %1': (', Maßstab %1', '，尺度 %1'),
    'Cannot solve: %1': ('Nicht lösbar: %1', '无法求解：%1'),
    'Align by %n point pair(s)': ('Ausrichten an %n Punktpaar(en)', '按 %n 个点对对齐'),
    'Aligned by point pairs: %1': ('An Punktpaaren ausgerichtet: %1', '已按点对对齐：%1'),
    'Nudge': ('Verschieben', '微调'),
    'No fine stage': ('Keine Feinregistrierung', '无精配准阶段'),
    'cost %1 → %2': ('Kosten %1 → %2', '代价 %1 → %2'),
    'inliers (max %L1)': ('Inlier (max. %L1)', '内点（最多 %L1）'),
    '%n iteration(s)': ('%n Iteration(en)', '%n 次迭代'),
    'Registration %1 (%2): %3, fitness %4 %, RMSE %5 cm, %6 s': ('Registrierung %1 (%2): %3, Fitness %4 %, RMSE %5 cm, %6 s', '配准 %1（%2）：%3，吻合度 %4 %，RMSE %5 厘米，%6 秒'),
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
    'Done in %1 s': ('Fertig in %1 s', '用时 %1 秒完成'),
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
    '%1 in %2 s · %L3 → %L4 source points, %L5 → %L6 scan points · %L7 correspondences, %L8 coarse inliers\nrotation (w x y z) %9 %10 %11 %12 · translation %13 %14 %15 m': ('%1 in %2 s · %L3 → %L4 Quellpunkte, %L5 → %L6 Scanpunkte · %L7 Korrespondenzen, %L8 grobe Inlier\nRotation (w x y z) %9 %10 %11 %12 · Translation %13 %14 %15 m', '%1，用时 %2 秒 · 源点 %L3 → %L4，扫描点 %L5 → %L6 · %L7 个对应关系，%L8 个粗配准内点\n旋转 (w x y z) %9 %10 %11 %12 · 平移 %13 %14 %15 米'),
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
}

LANGUAGES = {"de": 0, "zh_CN": 1}


def fill(path: Path, language: str) -> int:
    tree = ET.parse(path)
    missing = 0
    for message in tree.iter("message"):
        source = message.findtext("source")
        translation = message.find("translation")
        if language == "en":
            entry = source if message.get("numerus") != "yes" else ("%n file", "%n files")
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
