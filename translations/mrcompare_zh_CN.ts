<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="zh_CN">
<context>
    <name>mrc::studio::AssetLoader</name>
    <message>
        <source>%1: out of memory</source>
        <translation>%1：内存不足</translation>
    </message>
</context>
<context>
    <name>mrc::studio::AssetPanel</name>
    <message>
        <source>Colour of the asset</source>
        <translation>资源颜色</translation>
    </message>
    <message>
        <source>Appearance</source>
        <translation>外观</translation>
    </message>
    <message>
        <source>Colours</source>
        <translation>颜色</translation>
    </message>
    <message>
        <source>Own colours</source>
        <translation>自身颜色</translation>
    </message>
    <message>
        <source>Single colour</source>
        <translation>单一颜色</translation>
    </message>
    <message>
        <source>Choose the single colour</source>
        <translation>选择单一颜色</translation>
    </message>
    <message>
        <source>Point size</source>
        <translation>点大小</translation>
    </message>
    <message>
        <source>Opacity</source>
        <translation>不透明度</translation>
    </message>
    <message>
        <source>Import options</source>
        <translation>导入选项</translation>
    </message>
    <message>
        <source>Reload with these options</source>
        <translation>使用这些选项重新加载</translation>
    </message>
    <message>
        <source>Select an asset in the scene to see its properties.</source>
        <translation>在场景中选择一个资源以查看其属性。</translation>
    </message>
    <message>
        <source>File: %1
Format: %2

%3</source>
        <translation>文件：%1
格式：%2

%3</translation>
    </message>
</context>
<context>
    <name>mrc::studio::FilterPanel</name>
    <message>
        <source>Source filters of the selected reconstruction</source>
        <translation>所选重建的源过滤器</translation>
    </message>
    <message>
        <source>Radius crop</source>
        <translation>半径裁剪</translation>
    </message>
    <message>
        <source>Density (cell, min. splats)</source>
        <translation>密度（单元，最少高斯点数）</translation>
    </message>
    <message>
        <source>Minimum opacity</source>
        <translation>最小不透明度</translation>
    </message>
    <message>
        <source>Auto (median)</source>
        <translation>自动（中位数）</translation>
    </message>
    <message>
        <source>Removed splats:</source>
        <translation>被移除的高斯点：</translation>
    </message>
    <message>
        <source>Hide</source>
        <translation>隐藏</translation>
    </message>
    <message>
        <source>Dim</source>
        <translation>变暗</translation>
    </message>
    <message>
        <source>Show in red</source>
        <translation>以红色显示</translation>
    </message>
    <message>
        <source>Colour by anisotropy ρ</source>
        <translation>按各向异性 ρ 着色</translation>
    </message>
    <message>
        <source>Open a reconstruction to filter it.</source>
        <translation>打开一个重建以进行过滤。</translation>
    </message>
    <message>
        <source>Anisotropy threshold τ</source>
        <translation>各向异性阈值 τ</translation>
    </message>
    <message>
        <source>Anisotropy threshold τ = %1</source>
        <translation>各向异性阈值 τ = %1</translation>
    </message>
    <message>
        <source>Anisotropy threshold τ = %1 (median)</source>
        <translation>各向异性阈值 τ = %1（中位数）</translation>
    </message>
    <message>
        <source>Kept %L1 of %L2 splats (%3 %), filtered in %4 ms</source>
        <translation>保留 %L2 个高斯点中的 %L1 个（%3 %），过滤用时 %4 毫秒</translation>
    </message>
    <message>
        <source>Crop centre (m)</source>
        <translation>裁剪中心 (m)</translation>
    </message>
    <message>
        <source>Box region</source>
        <translation>长方体区域</translation>
    </message>
    <message>
        <source>Fit to splats</source>
        <translation>适配到高斯点</translation>
    </message>
    <message>
        <source>Place the box around the splats, a tenth inside each side</source>
        <translation>将长方体放在高斯点周围，每侧向内缩进十分之一</translation>
    </message>
    <message>
        <source>%1 × %2 × %3 m</source>
        <translation>%1 × %2 × %3 米</translation>
    </message>
</context>
<context>
    <name>mrc::studio::MainWindow</name>
    <message>
        <source>MR-Compare Studio</source>
        <translation>MR-Compare Studio</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Open...</source>
        <translation>打开(&amp;O)...</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;About MR-Compare Studio</source>
        <translation>关于 MR-Compare Studio(&amp;A)</translation>
    </message>
    <message>
        <source>Open a reconstruction or a scan (File &gt; Open) to see what it holds.</source>
        <translation>打开一个重建或扫描（文件 &gt; 打开）以查看其内容。</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>就绪</translation>
    </message>
    <message>
        <source>Error: %1</source>
        <translation>错误：%1</translation>
    </message>
    <message numerus="yes">
        <source>Opened %n file(s)</source>
        <translation>
            <numerusform>已打开 %n 个文件</numerusform></translation>
    </message>
    <message>
        <source>Open reconstructions and scans</source>
        <translation>打开重建和扫描</translation>
    </message>
    <message>
        <source>About MR-Compare Studio</source>
        <translation>关于 MR-Compare Studio</translation>
    </message>
    <message>
        <source>MR-Compare Studio %1
Compare 3D reconstructions with the room they came from.</source>
        <translation>MR-Compare Studio %1
将三维重建与其来源的真实房间进行比较。</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>日志</translation>
    </message>
    <message>
        <source>3D files (*.ply *.spz *.splat *.ksplat *.sog *.pcd *.xyz *.csv *.obj *.glb *.gltf *.fbx *.stl *.pts);;All files (*)</source>
        <translation>三维文件 (*.ply *.spz *.splat *.ksplat *.sog *.pcd *.xyz *.csv *.obj *.glb *.gltf *.fbx *.stl *.pts);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Filters</source>
        <translation>过滤器</translation>
    </message>
    <message>
        <source>Loading cancelled.</source>
        <translation>已取消加载。</translation>
    </message>
    <message>
        <source>Loading cancelled</source>
        <translation>已取消加载</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Still loading; try again when it is done</source>
        <translation>仍在加载中；请稍后再试</translation>
    </message>
    <message numerus="yes">
        <source>Loading %n file(s)...</source>
        <translation>
            <numerusform>正在加载 %n 个文件...</numerusform></translation>
    </message>
    <message>
        <source>Scene</source>
        <translation>场景</translation>
    </message>
    <message>
        <source>Properties</source>
        <translation>属性</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Reset view</source>
        <translation>重置视图(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Isometric</source>
        <translation>等轴测(&amp;I)</translation>
    </message>
    <message>
        <source>&amp;Top</source>
        <translation>顶视图(&amp;T)</translation>
    </message>
    <message>
        <source>&amp;Front</source>
        <translation>前视图(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Side by side (reconstructions | scans)</source>
        <translation>并排显示（重建 | 扫描）(&amp;S)</translation>
    </message>
    <message>
        <source>Point (%1, %2, %3) m</source>
        <translation>点 (%1, %2, %3) 米</translation>
    </message>
    <message>
        <source>Picked: %1</source>
        <translation>已拾取：%1</translation>
    </message>
    <message>
        <source>Reloading %1...</source>
        <translation>正在重新加载 %1...</translation>
    </message>
</context>
<context>
    <name>mrc::studio::ParameterEditor</name>
    <message>
        <source>%1
Default: %2</source>
        <translation>%1
默认值：%2</translation>
    </message>
</context>
<context>
    <name>mrc::studio::SceneTree</name>
    <message>
        <source>Asset</source>
        <translation>资源</translation>
    </message>
    <message>
        <source>Elements</source>
        <translation>元素数</translation>
    </message>
    <message>
        <source>Reconstructions</source>
        <translation>重建</translation>
    </message>
    <message>
        <source>Scans</source>
        <translation>扫描</translation>
    </message>
</context>
</TS>