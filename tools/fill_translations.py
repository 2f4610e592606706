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
