<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="zh_CN">
<context>
    <name>AssetFacts</name>
    <message>
        <source>metres</source>
        <translation>米</translation>
    </message>
    <message>
        <source>centimetres</source>
        <translation>厘米</translation>
    </message>
    <message>
        <source>millimetres</source>
        <translation>毫米</translation>
    </message>
    <message>
        <source>inches</source>
        <translation>英寸</translation>
    </message>
    <message>
        <source>feet</source>
        <translation>英尺</translation>
    </message>
    <message>
        <source>format</source>
        <translation>格式</translation>
    </message>
    <message>
        <source>3D Gaussian splats</source>
        <translation>3D 高斯泼溅</translation>
    </message>
    <message>
        <source>triangle mesh</source>
        <translation>三角网格</translation>
    </message>
    <message>
        <source>point cloud</source>
        <translation>点云</translation>
    </message>
    <message>
        <source>read by the '%1' importer</source>
        <translation>由“%1”导入器读取</translation>
    </message>
    <message>
        <source>file size</source>
        <translation>文件大小</translation>
    </message>
    <message>
        <source>%1; in memory %2</source>
        <translation>%1；内存中 %2</translation>
    </message>
    <message>
        <source>splats</source>
        <translation>泼溅</translation>
    </message>
    <message>
        <source>vertices</source>
        <translation>顶点</translation>
    </message>
    <message>
        <source>points</source>
        <translation>点</translation>
    </message>
    <message>
        <source>faces</source>
        <translation>面</translation>
    </message>
    <message numerus="yes">
        <source>%1; %n texture(s)</source>
        <translation>
            <numerusform>%1；%n 个纹理</numerusform></translation>
    </message>
    <message>
        <source>, scaled to metres</source>
        <translation>，已换算为米</translation>
    </message>
    <message>
        <source>; the file's up axis %1</source>
        <translation>；文件的向上轴 %1</translation>
    </message>
    <message>
        <source>units</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>up</source>
        <translation>向上轴</translation>
    </message>
    <message>
        <source>+y, as in the file</source>
        <translation>+y，与文件相同</translation>
    </message>
    <message>
        <source>the file's %1, turned to the world's +y</source>
        <translation>文件的 %1，已转到世界的 +y</translation>
    </message>
    <message>
        <source>bounds (m)</source>
        <translation>范围（米）</translation>
    </message>
    <message>
        <source>bounds</source>
        <translation>范围</translation>
    </message>
    <message>
        <source>size (m)</source>
        <translation>尺寸（米）</translation>
    </message>
    <message>
        <source>size</source>
        <translation>尺寸</translation>
    </message>
    <message>
        <source>normals</source>
        <translation>法线</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <source>no</source>
        <translation>否</translation>
    </message>
    <message>
        <source>colours</source>
        <translation>颜色</translation>
    </message>
    <message>
        <source>scalar fields</source>
        <translation>标量字段</translation>
    </message>
    <message>
        <source>SH degree</source>
        <translation>SH 阶数</translation>
    </message>
    <message>
        <source>2D Gaussians (surfels)</source>
        <translation>2D 高斯（面元）</translation>
    </message>
    <message>
        <source>antialiased</source>
        <translation>抗锯齿</translation>
    </message>
    <message>
        <source>axes</source>
        <translation>坐标轴</translation>
    </message>
    <message>
        <source>mean opacity</source>
        <translation>平均不透明度</translation>
    </message>
    <message>
        <source>anisotropy ρ</source>
        <translation>各向异性 ρ</translation>
    </message>
    <message>
        <source>min %1  median %2  max %3</source>
        <translation>最小 %1  中位数 %2  最大 %3</translation>
    </message>
    <message>
        <source>log10 ρ histogram (half decades from %1 to %2)</source>
        <translation>log10 ρ 直方图（半个数量级，从 %1 到 %2）</translation>
    </message>
    <message>
        <source>warning: %1</source>
        <translation>警告：%1</translation>
    </message>
</context>
<context>
    <name>PipelineParameters</name>
    <message>
        <source>Apply the source filters below to the reconstruction</source>
        <translation>对重建应用下面的源过滤器</translation>
    </message>
    <message>
        <source>Keep source points within this distance of the crop centre (paper: 10 m)</source>
        <translation>保留距裁剪中心在此距离以内的源点（论文：10 米）</translation>
    </message>
    <message>
        <source>Cell size of the voxel-hash density filter on the source (paper: 0.2 m)</source>
        <translation>源的体素哈希密度过滤单元大小（论文：0.2 米）</translation>
    </message>
    <message>
        <source>Keep a source point when its cell holds at least this many (paper: 3; 1 = off)</source>
        <translation>单元内点数至少为此值时保留源点（论文：3；1 = 关闭）</translation>
    </message>
    <message>
        <source>Anisotropy threshold: keep splats with min σ / max σ at most this; -1 = the median (paper's default)</source>
        <translation>各向异性阈值：保留最小 σ / 最大 σ 不超过此值的泼溅；-1 = 中位数（论文默认）</translation>
    </message>
    <message>
        <source>Keep splats at least this opaque (0 = off)</source>
        <translation>保留不透明度至少为此值的泼溅（0 = 关闭）</translation>
    </message>
    <message>
        <source>Meshes: register this many area-weighted samples of the surface (0 = the mesh's vertices)</source>
        <translation>网格：配准这么多按面积加权的表面采样点（0 = 网格顶点）</translation>
    </message>
    <message>
        <source>Apply the density filter to the scan (removes transient returns)</source>
        <translation>对扫描应用密度过滤（去除瞬时回波）</translation>
    </message>
    <message>
        <source>Cell size of the scan's density filter (paper: 0.2 m)</source>
        <translation>扫描密度过滤的单元大小（论文：0.2 米）</translation>
    </message>
    <message>
        <source>Keep a scan point when its cell holds at least this many (paper: 3)</source>
        <translation>单元内点数至少为此值时保留扫描点（论文：3）</translation>
    </message>
    <message>
        <source>Voxel size both clouds are downsampled to for features (paper: 0.1 m)</source>
        <translation>计算特征时两个点云降采样的体素大小（论文：0.1 米）</translation>
    </message>
    <message>
        <source>Radius of the normal estimation (paper: 0.4 m)</source>
        <translation>法线估计半径（论文：0.4 米）</translation>
    </message>
    <message>
        <source>Radius of the FPFH descriptors (paper: 0.8 m)</source>
        <translation>FPFH 描述子半径（论文：0.8 米）</translation>
    </message>
    <message>
        <source>Keep only matches that are each other's nearest in feature space</source>
        <translation>只保留在特征空间中互为最近的匹配</translation>
    </message>
    <message>
        <source>When mutual matching keeps fewer than this, every forward match is kept (sparse clouds)</source>
        <translation>互为最近匹配少于此数时保留所有正向匹配（稀疏点云）</translation>
    </message>
    <message>
        <source>When the coarse stage finds too small a consistent set among the mutual matches, run it again on every forward match</source>
        <translation>粗配准在互为最近的匹配中找到的一致集合太小时，用所有正向匹配再运行一次</translation>
    </message>
    <message>
        <source>Lowe's ratio test threshold (1 = off; off by default: rooms are repetitive)</source>
        <translation>Lowe 比率检验阈值（1 = 关闭；默认关闭：房间结构重复）</translation>
    </message>
    <message>
        <source>Keypoints per cloud at most: a larger room is downsampled more coarsely for features (0 = no limit)</source>
        <translation>每个点云最多关键点数：较大的房间在计算特征时降采样得更粗（0 = 不限）</translation>
    </message>
    <message>
        <source>Keep at most this many correspondences, the best by descriptor distance</source>
        <translation>最多保留这么多对应，按描述子距离取最佳</translation>
    </message>
    <message>
        <source>TLS-clique noise bound β: the largest error of an inlier correspondence (paper: 0.1 m)</source>
        <translation>TLS-clique 噪声界限 β：内点对应的最大误差（论文：0.1 米）</translation>
    </message>
    <message>
        <source>Time budget of the exact maximum-clique search; the heuristic clique otherwise</source>
        <translation>精确最大团搜索的时间上限；超时则用启发式团</translation>
    </message>
    <message>
        <source>Estimate a scale too (for reconstructions of unknown scale)</source>
        <translation>同时估计尺度（用于尺度未知的重建）</translation>
    </message>
    <message>
        <source>Fewer clique members than this: the coarse result is invalid</source>
        <translation>团成员少于此数：粗配准结果无效</translation>
    </message>
    <message>
        <source>TurboClique: two matches are compatible when their lengths differ by less than this</source>
        <translation>TurboClique：两个匹配的长度相差小于此值时相容</translation>
    </message>
    <message>
        <source>TurboClique: pivot edges by second-order compatibility</source>
        <translation>TurboClique：按二阶相容性选取的枢轴边数</translation>
    </message>
    <message>
        <source>TurboClique: a match within this of a hypothesis is an inlier</source>
        <translation>TurboClique：与假设相距在此以内的匹配为内点</translation>
    </message>
    <message>
        <source>RANSAC iterations (paper: 200; robust preset 100 000)</source>
        <translation>RANSAC 迭代次数（论文：200；鲁棒预设 100 000）</translation>
    </message>
    <message>
        <source>RANSAC correspondence distance (paper: 0.25 m)</source>
        <translation>RANSAC 对应距离（论文：0.25 米）</translation>
    </message>
    <message>
        <source>RANSAC: sampled points at least this far apart (paper: 0.05 m)</source>
        <translation>RANSAC：采样点之间至少相距此距离（论文：0.05 米）</translation>
    </message>
    <message>
        <source>RANSAC random seed (same seed, same result)</source>
        <translation>RANSAC 随机种子（相同种子，相同结果）</translation>
    </message>
    <message>
        <source>FGR iterations (FGR's default: 64)</source>
        <translation>FGR 迭代次数（FGR 默认：64）</translation>
    </message>
    <message>
        <source>FGR: final scale of the Geman-McClure kernel</source>
        <translation>FGR：Geman-McClure 核的最终尺度</translation>
    </message>
    <message>
        <source>Fine stage: pairs farther apart than this are ignored (paper: 0.2 m)</source>
        <translation>精配准阶段：距离超过此值的点对被忽略（论文：0.2 米）</translation>
    </message>
    <message>
        <source>VGICP voxel size (paper: 0.3 m)</source>
        <translation>VGICP 体素大小（论文：0.3 米）</translation>
    </message>
    <message>
        <source>Neighbours for each point's covariance (GICP, VGICP)</source>
        <translation>每个点协方差的邻点数（GICP、VGICP）</translation>
    </message>
    <message>
        <source>Fine stage iterations at most (paper: 300)</source>
        <translation>精配准阶段最多迭代次数（论文：300）</translation>
    </message>
    <message>
        <source>Both clouds are downsampled to this for the fine stage</source>
        <translation>精配准阶段两个点云都降采样到此尺寸</translation>
    </message>
    <message>
        <source>A source point within this of the scan counts as an inlier of the result</source>
        <translation>距扫描在此距离以内的源点计为结果的内点</translation>
    </message>
    <message>
        <source>Verdict: how far the check for a better place shifts the result, each way</source>
        <translation>判定：寻找更好位置时结果在每个方向上平移多远</translation>
    </message>
    <message>
        <source>Verdict: how far a turned placement may move along each of the scan's axes to lay its profile over the scan's, each way</source>
        <translation>判定：旋转后的位姿沿扫描各轴可移动多远以使其剖面与扫描的剖面重合（每个方向）</translation>
    </message>
    <message>
        <source>Verdict: also try the placement turned by each symmetry of a box-like room, and take one that fits clearly better (1 = on)</source>
        <translation>判定：也尝试按盒状房间的每种对称旋转后的位姿，并采用明显更吻合的一个（1 = 开启）</translation>
    </message>
    <message>
        <source>Below this share of inliers the result is invalid</source>
        <translation>内点比例低于此值时结果无效</translation>
    </message>
    <message>
        <source>Length unit of the file's coordinates: auto (what the file states; otherwise metres, or millimetres when the model is over 100 units across, with a warning), m, cm, mm, in or ft</source>
        <translation>文件坐标的长度单位：auto（采用文件声明的单位；否则为米，若模型跨度超过 100 个单位则为毫米，并给出警告），m、cm、mm、in 或 ft</translation>
    </message>
    <message>
        <source>Axes the file's coordinates are in: auto (RUB for versions 3-4 as the specification says, RDF for older files), RUB or RDF; splats are converted to RDF</source>
        <translation>文件坐标所用的坐标轴：auto（按规范，版本 3-4 为 RUB，较旧文件为 RDF）、RUB 或 RDF；高斯点会转换为 RDF</translation>
    </message>
    <message>
        <source>The points are in Unity's left-handed axes (as the headset app writes them): negate z into the right-handed frame</source>
        <translation>点位于 Unity 的左手坐标系中（头显应用即如此写入）：将 z 取反以转换到右手坐标系</translation>
    </message>
    <message>
        <source>The file's axis that points up: auto (what the file or its format states, else a guess from a room's shape, else +y), or +x, -x, +y, -y, +z, -z</source>
        <translation>文件中朝上的坐标轴：auto（采用文件或其格式的声明，否则根据房间形状推测，再否则为 +y），或 +x、-x、+y、-y、+z、-z</translation>
    </message>
</context>
<context>
    <name>ReadWarning</name>
    <message>
        <source>%1: the file states no unit and spans %2 units: taken as millimetres (set %3 to override)</source>
        <translation>%1：文件未说明单位，跨度为 %2 个单位：按毫米读取（可用%3更改）</translation>
    </message>
    <message>
        <source>%1: texture '%2' could not be read; the material is shown untextured</source>
        <translation>%1：无法读取纹理“%2”；材质将不带纹理显示</translation>
    </message>
    <message>
        <source>%1: skipped %2 faces that are not triangles</source>
        <translation>%1：跳过了 %2 个非三角形的面</translation>
    </message>
    <message>
        <source>%1: dropped %2 faces with NaN or infinite vertices</source>
        <translation>%1：丢弃了 %2 个含 NaN 或无穷大顶点的面</translation>
    </message>
    <message>
        <source>%1: material library not found; materials use the default grey</source>
        <translation>%1：未找到材质库；材质使用默认灰色</translation>
    </message>
    <message>
        <source>%1: texture '%2' could not be read</source>
        <translation>%1：无法读取纹理“%2”</translation>
    </message>
    <message>
        <source>%1: skipped %2 faces with missing or out-of-range references</source>
        <translation>%1：跳过了 %2 个引用缺失或越界的面</translation>
    </message>
    <message>
        <source>%1: skipped %2 degenerate triangles</source>
        <translation>%1：跳过了 %2 个退化三角形</translation>
    </message>
    <message>
        <source>%1: ignored vertex properties: %2</source>
        <translation>%1：忽略的顶点属性：%2</translation>
    </message>
    <message>
        <source>%1: splat %2: dropped %3 splats with NaN or infinite values (this is the first)</source>
        <translation>%1：高斯点 %2：丢弃了 %3 个含 NaN 或无穷大值的高斯点（这是第一个）</translation>
    </message>
    <message>
        <source>%1: splat %2: %3 splats had a zero rotation quaternion, replaced by identity (this is the first)</source>
        <translation>%1：高斯点 %2：%3 个高斯点的旋转四元数为零，已替换为单位四元数（这是第一个）</translation>
    </message>
    <message>
        <source>%1: %2 %3: dropped %4 points with NaN or infinite coordinates (this is the first)</source>
        <translation>%1：%2 %3：丢弃了 %4 个含 NaN 或无穷大坐标的点（这是第一个）</translation>
    </message>
    <message>
        <source>%1: %2 quaternions had an invalid tag (identity used)</source>
        <translation>%1：%2 个四元数的标记无效（已使用单位四元数）</translation>
    </message>
    <message>
        <source>%1: header says %2 splats, sections hold %3</source>
        <translation>%1：文件头称有 %2 个高斯点，各段共含 %3 个</translation>
    </message>
    <message>
        <source>%1: SH degree 4 is kept only up to degree 3</source>
        <translation>%1：4 阶球谐仅保留到 3 阶</translation>
    </message>
    <message>
        <source>%1: %2 bytes after the splat data ignored (extension records)</source>
        <translation>%1：忽略了高斯点数据之后的 %2 字节（扩展记录）</translation>
    </message>
    <message>
        <source>%1: %2 bytes after the splat data ignored</source>
        <translation>%1：忽略了高斯点数据之后的 %2 字节</translation>
    </message>
    <message>
        <source>%1: byte %2: SPZ extension %3 (%4 bytes) not interpreted</source>
        <translation>%1：字节 %2：未解析 SPZ 扩展 %3（%4 字节）</translation>
    </message>
    <message>
        <source>%1: byte %2: extra stream %3 ignored</source>
        <translation>%1：字节 %2：忽略了额外的数据流 %3</translation>
    </message>
    <message>
        <source>%1: %2 trailing bytes ignored</source>
        <translation>%1：忽略了末尾多余的 %2 字节</translation>
    </message>
    <message>
        <source>%1: dropped %2 points with NaN or infinite coordinates</source>
        <translation>%1：丢弃了 %2 个含 NaN 或无穷大坐标的点</translation>
    </message>
    <message>
        <source>%1: up axis %2, %3</source>
        <translation>%1：向上轴 %2，%3</translation>
    </message>
</context>
<context>
    <name>RegistrationReport</name>
    <message>
        <source>Distance of each source point to the scan</source>
        <translation>每个源点到扫描的距离</translation>
    </message>
    <message>
        <source>cm</source>
        <translation>厘米</translation>
    </message>
    <message>
        <source>points</source>
        <translation>点</translation>
    </message>
    <message>
        <source>distance to the nearest scan point, cm</source>
        <translation>到最近扫描点的距离（厘米）</translation>
    </message>
    <message>
        <source>the source or target file is not available: no pictures and no residual map</source>
        <translation>源文件或目标文件不可用：没有图片，也没有残差图</translation>
    </message>
    <message>
        <source>Fine stage: cost</source>
        <translation>精配准阶段：代价</translation>
    </message>
    <message>
        <source>Fine stage: inliers</source>
        <translation>精配准阶段：内点</translation>
    </message>
    <message>
        <source>iteration</source>
        <translation>迭代</translation>
    </message>
    <message>
        <source>cost</source>
        <translation>代价</translation>
    </message>
    <message>
        <source>inliers</source>
        <translation>内点</translation>
    </message>
    <message>
        <source>no overlay or residual-map picture: %1</source>
        <translation>没有叠加图或残差图：%1</translation>
    </message>
    <message>
        <source>Registration report</source>
        <translation>配准报告</translation>
    </message>
    <message>
        <source>Note: %1</source>
        <translation>注意：%1</translation>
    </message>
    <message>
        <source>Doubtful: the pose may be wrong</source>
        <translation>存疑：位姿可能有误</translation>
    </message>
    <message>
        <source>Registration failed</source>
        <translation>配准失败</translation>
    </message>
    <message>
        <source>Registered, with doubts</source>
        <translation>已配准，但存疑</translation>
    </message>
    <message>
        <source>Registered</source>
        <translation>已配准</translation>
    </message>
    <message>
        <source>%1 % of the source within %2 cm of the scan, inlier RMSE %3 cm</source>
        <translation>%1% 的源点距扫描 %2 厘米以内，内点 RMSE %3 厘米</translation>
    </message>
    <message>
        <source>Residuals: %1 % within 1 cm, %2 % within 2 cm, %3 % within 5 cm; median %4 cm</source>
        <translation>残差：%1% 在 1 厘米以内，%2% 在 2 厘米以内，%3% 在 5 厘米以内；中位数 %4 厘米</translation>
    </message>
    <message>
        <source>Inputs</source>
        <translation>输入</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>源</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>目标</translation>
    </message>
    <message>
        <source>read as %1, up %2 (%3)</source>
        <translation>读取为 %1，向上 %2（%3）</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>点数</translation>
    </message>
    <message>
        <source>%1 source (%2 after filters), %3 target (%4 after filters)</source>
        <translation>源 %1（过滤后 %2），目标 %3（过滤后 %4）</translation>
    </message>
    <message>
        <source>Anchored to</source>
        <translation>锚定于</translation>
    </message>
    <message>
        <source>%1 %2, up %3</source>
        <translation>%1 %2，向上 %3</translation>
    </message>
    <message>
        <source>Transform (source to target, metres)</source>
        <translation>变换（源到目标，米）</translation>
    </message>
    <message>
        <source>Quaternion (w, x, y, z) %1; translation %2 m</source>
        <translation>四元数 (w, x, y, z) %1；平移 %2 米</translation>
    </message>
    <message>
        <source>; max clique %1 (exact)</source>
        <translation>；最大团 %1（精确）</translation>
    </message>
    <message>
        <source>; max clique %1 (the exact search hit its time budget: the best found)</source>
        <translation>；最大团 %1（精确搜索达到时间上限：已找到的最佳）</translation>
    </message>
    <message>
        <source>Methods: coarse %1, fine %2; %3 correspondences, %4 coarse inliers%5.</source>
        <translation>方法：粗配准 %1，精配准 %2；%3 个对应，%4 个粗配准内点%5。</translation>
    </message>
    <message>
        <source>Time:%1</source>
        <translation>时间：%1</translation>
    </message>
    <message>
        <source>Overlay: the registered source in orange, see-through, over the scan in blue; where they coincide the two mix</source>
        <translation>叠加：已配准的源以半透明橙色显示在蓝色扫描之上；两者重合处颜色混合</translation>
    </message>
    <message>
        <source>Residuals and convergence</source>
        <translation>残差与收敛</translation>
    </message>
    <message>
        <source>Residual map: each source point by its distance to the nearest scan point (the scan in grey), on the scale below</source>
        <translation>残差图：每个源点按其到最近扫描点的距离着色（扫描为灰色），色标见下方</translation>
    </message>
    <message>
        <source>Residual histogram; the last bar holds %1 cm and beyond</source>
        <translation>残差直方图；最后一栏包含 %1 厘米及以上</translation>
    </message>
    <message>
        <source>Residual histogram (dashed: %1 cm); the last bar holds %2 cm and beyond</source>
        <translation>残差直方图（虚线：%1 厘米）；最后一栏包含 %2 厘米及以上</translation>
    </message>
    <message>
        <source>Fine stage: cost and inliers per iteration</source>
        <translation>精配准阶段：每次迭代的代价和内点</translation>
    </message>
    <message>
        <source>No fine stage ran.</source>
        <translation>未运行精配准阶段。</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>The settings of the stages that ran (%1); the others' are in the result document.</source>
        <translation>已运行阶段的设置（%1）；其余的见结果文档。</translation>
    </message>
    <message>
        <source>methods not recorded</source>
        <translation>未记录方法</translation>
    </message>
    <message>
        <source>auto (the median ρ: %1 used)</source>
        <translation>自动（ρ 的中位数：使用 %1）</translation>
    </message>
    <message>
        <source>auto (the median ρ)</source>
        <translation>自动（ρ 的中位数）</translation>
    </message>
</context>
<context>
    <name>Scale</name>
    <message>
        <source>%1 mm</source>
        <translation>%1 毫米</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 米</translation>
    </message>
    <message>
        <source>as the paper's</source>
        <translation>与论文相同</translation>
    </message>
    <message>
        <source>the paper's × %1</source>
        <translation>论文的 × %1</translation>
    </message>
    <message>
        <source>the paper's / %1</source>
        <translation>论文的 / %1</translation>
    </message>
    <message>
        <source>voxel %1 set: the other lengths × %2</source>
        <translation>已设定体素 %1：其他长度 × %2</translation>
    </message>
    <message>
        <source>fixed: voxel %1 as the preset gives it</source>
        <translation>固定：体素 %1，按预设给定</translation>
    </message>
    <message>
        <source>voxel %1 (%2), radii and distances %3 (set by the spacing)</source>
        <translation>体素 %1（%2），半径和距离 %3（由点间距决定）</translation>
    </message>
    <message>
        <source>voxel %1 (%2), radii and distances %3 (set by the thickness)</source>
        <translation>体素 %1（%2），半径和距离 %3（由厚度决定）</translation>
    </message>
    <message>
        <source>auto: median spacing %1 / %2, thickness %3 / %4, noise %5 / %6 (source / scan) → %7</source>
        <translation>自动：中位点间距 %1 / %2，厚度 %3 / %4，噪声 %5 / %6（源 / 扫描）→ %7</translation>
    </message>
    <message>
        <source>%1, fine stage GICP (sparse points)</source>
        <translation>%1，精配准使用 GICP（稀疏点）</translation>
    </message>
    <message>
        <source>%1, fitness within %2 (set by the noise)</source>
        <translation>%1，拟合距离 %2（由噪声决定）</translation>
    </message>
</context>
<context>
    <name>Setting</name>
    <message>
        <source>the units option</source>
        <translation>导入选项中的单位</translation>
    </message>
    <message>
        <source>up=+y</source>
        <translation>导入选项中的向上轴 +y</translation>
    </message>
    <message>
        <source>--voxel %1</source>
        <translation>体素 %1 米</translation>
    </message>
    <message>
        <source>--density off</source>
        <translation>关闭目标过滤器（扫描）下的密度</translation>
    </message>
    <message>
        <source>--radius</source>
        <translation>裁剪半径（参数）</translation>
    </message>
    <message>
        <source>--coarse tls</source>
        <translation>粗配准：TLS-clique</translation>
    </message>
    <message>
        <source>--coarse none --initial FILE</source>
        <translation>点对，然后“从此处精配准”</translation>
    </message>
    <message>
        <source>--retry</source>
        <translation>重试</translation>
    </message>
    <message>
        <source>--coarse ransac</source>
        <translation>粗配准：RANSAC</translation>
    </message>
</context>
<context>
    <name>UpAxis</name>
    <message>
        <source>guessed from the shape: %1 m along %2 against %3 m and %4 m (a room lies flat); %5 keeps the file's axes</source>
        <translation>根据形状推测：沿 %2 为 %1 米，另两边为 %3 米和 %4 米（房间是平躺的）；%5 可保留文件的坐标轴</translation>
    </message>
    <message>
        <source>guessed from the normals: %1 % face a viewer looking along +z, as in a depth camera's frame (x right, y down, z forward); %2 keeps the file's axes</source>
        <translation>根据法线推测：%1 % 朝向沿 +z 观察的视点，与深度相机坐标系一致（x 向右，y 向下，z 向前）；%2 可保留文件的坐标轴</translation>
    </message>
    <message>
        <source>as chosen (up=%1)</source>
        <translation>按所选（up=%1）</translation>
    </message>
    <message>
        <source>the file states %1</source>
        <translation>文件声明为 %1</translation>
    </message>
    <message>
        <source>3DGS in COLMAP's camera axes (RDF): y points down</source>
        <translation>COLMAP 相机坐标轴下的 3DGS（RDF）：y 朝下</translation>
    </message>
    <message>
        <source>the format's axes (%1): y points up</source>
        <translation>格式的坐标轴（%1）：y 朝上</translation>
    </message>
    <message>
        <source>no statement: +y, as the world</source>
        <translation>无声明：+y，与世界坐标一致</translation>
    </message>
    <message>
        <source>%1 (the format's convention says %2)</source>
        <translation>%1（格式约定为 %2）</translation>
    </message>
    <message>
        <source>the format's convention: %1</source>
        <translation>格式约定：%1</translation>
    </message>
</context>
<context>
    <name>Verdict</name>
    <message>
        <source>cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <source>%1: %2 inliers: the coarse stage is unreliable</source>
        <translation>%1：%2 个内点：粗配准不可靠</translation>
    </message>
    <message>
        <source>%1: at least 3 correspondences are needed</source>
        <translation>%1：至少需要 3 个对应点</translation>
    </message>
    <message>
        <source>%1: no compatible pair of correspondences</source>
        <translation>%1：没有相容的对应点对</translation>
    </message>
    <message>
        <source>fine stage needs at least 3 points on each side</source>
        <translation>精配准每侧至少需要 3 个点</translation>
    </message>
    <message>
        <source>fine stage lost its correspondences (%1 within %2 m)</source>
        <translation>精配准失去了对应点（%2 米内仅 %1 个）</translation>
    </message>
    <message>
        <source>did not converge in %1 iterations (the result may still be good: see the fitness)</source>
        <translation>%1 次迭代内未收敛（结果仍可能良好：请看拟合度）</translation>
    </message>
    <message>
        <source>(%1, %2, %3)</source>
        <translation>(%1, %2, %3)</translation>
    </message>
    <message>
        <source>better, though not clearly</source>
        <translation>更好，但不明显</translation>
    </message>
    <message>
        <source>nearly as well</source>
        <translation>几乎同样好</translation>
    </message>
    <message>
        <source>the density filter (cells of %1 m, 3 points) removed most points, as it does on sparse scans: %2</source>
        <translation>密度过滤器（%1 米单元，3 个点）移除了大部分点，稀疏扫描常会如此：%2</translation>
    </message>
    <message>
        <source>a larger %1, or check that the files hold the clouds you meant</source>
        <translation>更大的%1，或检查文件是否包含您想要的点云</translation>
    </message>
    <message>
        <source>the fine stage alone needs a start near the truth: run with a coarse stage (%1), or place the source nearer first</source>
        <translation>仅精配准需要接近真值的初始位姿：请启用粗配准（%1），或先把源放得更近</translation>
    </message>
    <message>
        <source>few feature matches; a larger voxel (%1), or %2</source>
        <translation>特征匹配很少；更大的体素（%1），或%2</translation>
    </message>
    <message>
        <source>%1 or %2, %3, or %4 (which tries these); if the clouds overlap only in part, fitness counts the whole source</source>
        <translation>%1 或 %2、%3，或%4（会逐一尝试这些）；若点云仅部分重叠，拟合度按整个源计算</translation>
    </message>
    <message>
        <source>try: %1</source>
        <translation>建议：%1</translation>
    </message>
    <message>
        <source>twice the scale (voxel %1 m)</source>
        <translation>两倍尺度（体素 %1 米）</translation>
    </message>
    <message>
        <source>half the scale (voxel %1 m)</source>
        <translation>一半尺度（体素 %1 米）</translation>
    </message>
    <message>
        <source>coarse stage %1</source>
        <translation>粗配准 %1</translation>
    </message>
    <message>
        <source>as asked</source>
        <translation>按要求</translation>
    </message>
    <message>
        <source>%1 attempts, none valid</source>
        <translation>%1 次尝试，均无效</translation>
    </message>
    <message>
        <source>%1 attempts, none valid; %2</source>
        <translation>%1 次尝试，均无效；%2</translation>
    </message>
    <message>
        <source>after filtering, %1 source and %2 target points remain: too few to register</source>
        <translation>过滤后剩余 %1 个源点和 %2 个目标点：太少，无法配准</translation>
    </message>
    <message>
        <source>fine: %1</source>
        <translation>精配准：%1</translation>
    </message>
    <message>
        <source>turned: the registration's placement fitted %1%; turned %2° about the target's %3 axis%4 it fits %5%, and that placement is the result</source>
        <translation>已旋转：配准的位姿拟合度为 %1%；绕目标的 %3 轴旋转 %2°%4后拟合度为 %5%，该位姿即为结果</translation>
    </message>
    <message>
        <source> (the last of its turns)</source>
        <translation>（其最后一次旋转）</translation>
    </message>
    <message>
        <source>only %1% of the source lies within %2 mm of the target (%3% required)</source>
        <translation>仅 %1% 的源点位于目标 %2 毫米以内（要求 %3%）</translation>
    </message>
    <message>
        <source>alike turned: turned %1° about the target's %2 axis the placement fits %3 (%4% against the result's %5%), so the fit cannot tell which is right (the object looks alike turned); check it against a view of the room</source>
        <translation>旋转后相似：绕目标的 %2 轴旋转 %1° 后位姿拟合得%3（%4%，结果为 %5%），因此拟合无法判断哪个正确（物体旋转后看起来相似）；请对照房间的视图检查</translation>
    </message>
    <message>
        <source>shifted: the registration's placement fitted %1%; moved by %2 m it fits %3%, and that placement is the result</source>
        <translation>已平移：配准的位姿拟合度为 %1%；平移 %2 米后拟合度为 %3%，该位姿即为结果</translation>
    </message>
    <message>
        <source>alike shifted: moved by %1 m the placement fits %2 (%3% against the result's %4%), so the fit cannot tell which is right; check it against a view of the room</source>
        <translation>平移后相似：平移 %1 米后位姿拟合得%2（%3%，结果为 %4%），因此拟合无法判断哪个正确；请对照房间的视图检查</translation>
    </message>
    <message>
        <source>the %1 axis</source>
        <translation>%1 轴</translation>
    </message>
    <message>
        <source>doubtful: moved %1 m along %2 it would lie on the target %3% instead of %4%: the pose may have slid and stopped short</source>
        <translation>存疑：沿 %2 移动 %1 米后，位于目标上的比例将是 %3% 而非 %4%：位姿可能滑动后停在了半途</translation>
    </message>
    <message>
        <source>doubtful: the geometry barely holds the pose along %1 (%2% of the source faces that way): it may have slid along it (a corridor, a single wall, a floor)</source>
        <translation>存疑：几何几乎无法沿 %1 约束位姿（%2% 的源朝向该方向）：位姿可能沿其滑动（走廊、单面墙、地面）</translation>
    </message>
    <message>
        <source>doubtful: the surfaces facing %1 lie off the target (%2% of the source faces that way, %3% of it on the target): the pose may have slid along them</source>
        <translation>存疑：朝向 %1 的表面偏离目标（%2% 的源朝向该方向，其中 %3% 位于目标上）：位姿可能沿它们滑动</translation>
    </message>
    <message>
        <source>doubtful: along %1 the inliers keep %2% of what the source's surfaces offer, while %3% of the source lies on the target: the surfaces facing that way lie off it, as after a slide</source>
        <translation>存疑：沿 %1 内点仅保留了源表面所提供约束的 %2%，而 %3% 的源位于目标上：朝向该方向的表面偏离目标，如同滑动之后</translation>
    </message>
    <message>
        <source>%1 correspondences: at least 3 are needed</source>
        <translation>%1 个对应点：至少需要 3 个</translation>
    </message>
    <message>
        <source>max clique of %1: no consistent correspondences</source>
        <translation>最大团为 %1：没有一致的对应点</translation>
    </message>
    <message>
        <source>max clique of %1 and %2 inliers: the coarse stage is unreliable</source>
        <translation>最大团为 %1，内点 %2 个：粗配准不可靠</translation>
    </message>
    <message>
        <source>the clique search hit its time budget with a small clique (%1); a larger consistent set may exist</source>
        <translation>团搜索在时间预算用尽时只找到小团（%1）；可能存在更大的一致集合</translation>
    </message>
    <message>
        <source>if the clouds overlap only in part, fitness counts the whole source; placed near the truth by hand, the fine stage alone (%1) may still register it</source>
        <translation>若点云仅部分重叠，拟合度按整个源计算；手动放到接近真值的位置后，仅精配准（%1）仍可能完成配准</translation>
    </message>
</context>
<context>
    <name>mrc::studio::AlignmentPanel</name>
    <message>
        <source>Double-click a point on the source, then the same point on the target; three or more pairs, spread out, fix the pose. View &gt; Side by side shows the two apart.</source>
        <translation>先双击源上的一个点，再双击目标上的同一点；三对或更多分散的点对即可确定位姿。视图 &gt; 并排 可将两者分开显示。</translation>
    </message>
    <message>
        <source>#</source>
        <translation>序号</translation>
    </message>
    <message>
        <source>Residual (cm)</source>
        <translation>残差 (厘米)</translation>
    </message>
    <message>
        <source>With scale</source>
        <translation>含尺度</translation>
    </message>
    <message>
        <source>Solve a similarity (for reconstructions of unknown scale) instead of a rigid transform</source>
        <translation>求解相似变换（用于尺度未知的重建）而非刚体变换</translation>
    </message>
    <message>
        <source>Solve and apply</source>
        <translation>求解并应用</translation>
    </message>
    <message>
        <source>Remove last</source>
        <translation>删除最后一个</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>清空</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>步长</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>（无）</translation>
    </message>
    <message>
        <source>Moves %1 onto %2 (as chosen in the Registration panel)</source>
        <translation>将 %1 移到 %2 上（按配准面板中的选择）</translation>
    </message>
    <message>
        <source>Pick at least three pairs (%1 so far).</source>
        <translation>请至少选取三对点（目前 %1 对）。</translation>
    </message>
    <message>
        <source>Cannot solve: %1</source>
        <translation>无法求解：%1</translation>
    </message>
    <message numerus="yes">
        <source>Align by %n point pair(s)</source>
        <translation>
            <numerusform>按 %n 个点对对齐</numerusform></translation>
    </message>
    <message>
        <source>Aligned by point pairs: %1</source>
        <translation>已按点对对齐：%1</translation>
    </message>
    <message>
        <source>Nudge</source>
        <translation>微调</translation>
    </message>
    <message>
        <source>Move and turn with handles in the viewport</source>
        <translation>在视图中用手柄移动和旋转</translation>
    </message>
    <message>
        <source>Move with handles</source>
        <translation>用手柄移动</translation>
    </message>
    <message>
        <source>Source, own frame (m)</source>
        <translation>源，自身坐标系（米）</translation>
    </message>
    <message>
        <source>Target, own frame (m)</source>
        <translation>目标，自身坐标系（米）</translation>
    </message>
    <message>
        <source>Nudge the source (world axes: x right, y up, z towards the Front view; turns about the source's centre)</source>
        <translation>微调源（世界坐标轴：x 向右，y 向上，z 朝向前视图；绕源的中心旋转）</translation>
    </message>
    <message>
        <source>Choose a source and a target in the Registration panel first</source>
        <translation>请先在配准面板中选择源和目标</translation>
    </message>
    <message>
        <source>Next: double-click a point on the source (%1)</source>
        <translation>下一步：双击源上的一个点（%1）</translation>
    </message>
    <message>
        <source>Next: double-click the same point on the target (%1)</source>
        <translation>下一步：双击目标上的同一点（%1）</translation>
    </message>
    <message>
        <source>Fit at this pose: %L1 % of the source within 5 cm of the target, %L2 % within 2 cm, median %L3 cm (%L4 points)</source>
        <translation>此位姿下的贴合度：源的 %L1 % 距目标不超过 5 厘米，%L2 % 不超过 2 厘米，中位数 %L3 厘米（%L4 个点）</translation>
    </message>
    <message>
        <source>RMS of the pairs %L1 cm%2</source>
        <translation>点对均方根误差 %L1 厘米%2</translation>
    </message>
    <message>
        <source>, scale %L1</source>
        <translation>，尺度 %L1</translation>
    </message>
</context>
<context>
    <name>mrc::studio::AnswerGrid</name>
    <message>
        <source>Answer</source>
        <translation>回答</translation>
    </message>
    <message>
        <source>Not answered yet</source>
        <translation>尚未回答</translation>
    </message>
    <message>
        <source>%1, %2 (%3)</source>
        <translation>%1，%2（%3）</translation>
    </message>
    <message>
        <source>replaced %1, %2 (%3)</source>
        <translation>替换了 %1，%2（%3）</translation>
    </message>
    <message>
        <source>%1 is not on this scale (%2 to %3)</source>
        <translation>%1 不在此量表上（%2 至 %3）</translation>
    </message>
    <message>
        <source>Answers are never deleted: type the right value to change it (the earlier one is kept as history)</source>
        <translation>回答永不删除：输入正确的值即可更改（之前的值保留为历史记录）</translation>
    </message>
</context>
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
    <name>mrc::studio::ConvergencePlot</name>
    <message>
        <source>No fine stage</source>
        <translation>无精配准阶段</translation>
    </message>
    <message>
        <source>inliers (max %L1)</source>
        <translation>内点（最多 %L1）</translation>
    </message>
    <message numerus="yes">
        <source>%n iteration(s)</source>
        <translation>
            <numerusform>%n 次迭代</numerusform></translation>
    </message>
    <message>
        <source>cost %L1 → %L2</source>
        <translation>代价 %L1 → %L2</translation>
    </message>
</context>
<context>
    <name>mrc::studio::EvaluationDialog</name>
    <message>
        <source>Browse...</source>
        <translation>浏览...</translation>
    </message>
    <message>
        <source>exit status %1</source>
        <translation>退出状态 %1</translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation>%1 失败：%2</translation>
    </message>
    <message>
        <source>mrcompare did not start (%1); it belongs in the studio's folder</source>
        <translation>mrcompare 未启动（%1）；它应位于工作室程序所在的文件夹</translation>
    </message>
    <message>
        <source>a reconstruction (open one in the studio)</source>
        <translation>一个重建（在工作室中打开）</translation>
    </message>
    <message>
        <source>the folder of images of the same views</source>
        <translation>相同视图的图像文件夹</translation>
    </message>
    <message>
        <source>an output folder</source>
        <translation>一个输出文件夹</translation>
    </message>
    <message>
        <source>Nothing was evaluated: give %1</source>
        <translation>未进行评估：请提供%1</translation>
    </message>
    <message>
        <source>Nothing was evaluated: %1 cannot be written</source>
        <translation>未进行评估：无法写入 %1</translation>
    </message>
    <message>
        <source>Rendering the viewpoints</source>
        <translation>正在渲染视点</translation>
    </message>
    <message>
        <source>Comparing with the images</source>
        <translation>正在与图像比较</translation>
    </message>
    <message>
        <source>Measuring at the markers</source>
        <translation>正在标记处测量</translation>
    </message>
    <message>
        <source>Visual consistency</source>
        <translation>视觉一致性</translation>
    </message>
    <message>
        <source>Registration error at the markers</source>
        <translation>标记处的配准误差</translation>
    </message>
    <message>
        <source>Left out</source>
        <translation>已略去</translation>
    </message>
    <message>
        <source>Evaluated: the tables and pictures are in %1</source>
        <translation>已评估：表格和图片位于 %1</translation>
    </message>
    <message>
        <source>Evaluate - MR-Compare Studio</source>
        <translation>评估 - MR-Compare Studio</translation>
    </message>
    <message>
        <source>Reconstruction</source>
        <translation>重建</translation>
    </message>
    <message>
        <source>Viewpoints: cameras.txt</source>
        <translation>视点：cameras.txt</translation>
    </message>
    <message>
        <source>Viewpoints: images.txt</source>
        <translation>视点：images.txt</translation>
    </message>
    <message>
        <source>Output folder</source>
        <translation>输出文件夹</translation>
    </message>
    <message>
        <source>Marker size</source>
        <translation>标记尺寸</translation>
    </message>
    <message>
        <source>Marker dictionary</source>
        <translation>标记字典</translation>
    </message>
    <message>
        <source>Evaluate</source>
        <translation>评估</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
    <message>
        <source>the trajectory's camera (fx,fy,cx,cy) and image size (WIDTHxHEIGHT)</source>
        <translation>轨迹的相机（fx,fy,cx,cy）和图像尺寸（宽x高）</translation>
    </message>
    <message>
        <source>Or a TUM trajectory</source>
        <translation>或 TUM 轨迹</translation>
    </message>
    <message>
        <source>Its camera: fx,fy,cx,cy</source>
        <translation>其相机：fx,fy,cx,cy</translation>
    </message>
    <message>
        <source>Its image size</source>
        <translation>其图像尺寸</translation>
    </message>
    <message>
        <source>LPIPS model, ONNX (optional)</source>
        <translation>LPIPS 模型，ONNX（可选）</translation>
    </message>
    <message>
        <source>the viewpoints (COLMAP cameras.txt and images.txt, a TUM trajectory, or the headset's viewpoints)</source>
        <translation>视点（COLMAP cameras.txt 和 images.txt、TUM 轨迹或头显的视点）</translation>
    </message>
    <message>
        <source>the markers' camera (the headset's viewpoints bring their own)</source>
        <translation>标记的相机（头显的视点自带相机）</translation>
    </message>
    <message>
        <source>Or the headset's viewpoints</source>
        <translation>或头显的视点</translation>
    </message>
    <message>
        <source>Images of the views (the headset's screenshots)</source>
        <translation>视图的图像（头显的截图）</translation>
    </message>
    <message>
        <source>ArUco markers</source>
        <translation>ArUco 标记</translation>
    </message>
    <message>
        <source>Marker camera</source>
        <translation>标记相机</translation>
    </message>
    <message>
        <source>Measure the registration error at the markers</source>
        <translation>在标记处测量配准误差</translation>
    </message>
    <message>
        <source>viewpoints.json (mrcompare-xr's viewpoint button)</source>
        <translation>viewpoints.json（mrcompare-xr 的视点按钮）</translation>
    </message>
    <message>
        <source>DISTS model, ONNX (optional)</source>
        <translation>DISTS 模型，ONNX（可选）</translation>
    </message>
</context>
<context>
    <name>mrc::studio::ExperimenterConsole</name>
    <message>
        <source>Everything in this room is answered</source>
        <translation>此房间的所有问题均已回答</translation>
    </message>
    <message>
        <source>Saved: %1 %2 = %3</source>
        <translation>已保存：%1 %2 = %3</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>未保存：%1</translation>
    </message>
    <message>
        <source>Typed: %1 (Enter stores it)</source>
        <translation>已输入：%1（按回车保存）</translation>
    </message>
    <message>
        <source>Participant</source>
        <translation>参与者</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>房间</translation>
    </message>
    <message>
        <source>Questionnaire</source>
        <translation>问卷</translation>
    </message>
    <message>
        <source>Next unanswered</source>
        <translation>下一个未回答</translation>
    </message>
    <message>
        <source>in the simulator</source>
        <translation>在模拟器中</translation>
    </message>
    <message>
        <source>Questionnaire in the headset</source>
        <translation>头显中的问卷</translation>
    </message>
    <message>
        <source>Open or close the questionnaire panel in the headset</source>
        <translation>在头显中打开或关闭问卷面板</translation>
    </message>
    <message>
        <source>%1 (room %2 of %3)</source>
        <translation>%1（第 %2 个房间，共 %3 个）</translation>
    </message>
    <message>
        <source>Show %1</source>
        <translation>显示 %1</translation>
    </message>
    <message>
        <source>Order: %1</source>
        <translation>顺序：%1</translation>
    </message>
    <message>
        <source>End headset session</source>
        <translation>结束头显会话</translation>
    </message>
    <message>
        <source>Start headset session</source>
        <translation>开始头显会话</translation>
    </message>
    <message>
        <source>No headset</source>
        <translation>无头显</translation>
    </message>
    <message>
        <source>The headset shows nothing of this study now</source>
        <translation>头显当前未显示本研究的内容</translation>
    </message>
    <message>
        <source>The headset shows %1 (%2 in %3)</source>
        <translation>头显正在显示 %1（%2，在 %3）</translation>
    </message>
    <message>
        <source>The study cannot be read: %1</source>
        <translation>无法读取研究：%1</translation>
    </message>
    <message>
        <source>Scale %1 to %2: %3</source>
        <translation>量表 %1 至 %2：%3</translation>
    </message>
    <message>
        <source>%1 of %2 answered in this room</source>
        <translation>此房间已回答 %1 / %2</translation>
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
        <source>Filtering %L1 splats...</source>
        <translation>正在过滤 %L1 个高斯点...</translation>
    </message>
    <message>
        <source>Show the filters in the view</source>
        <translation>在视图中显示过滤效果</translation>
    </message>
    <message>
        <source>Off: the reconstruction as captured. On: what the filters below remove is hidden, dimmed or shown in red.</source>
        <translation>关闭：按拍摄原样显示重建。开启：下方过滤器去除的部分将被隐藏、变暗或以红色显示。</translation>
    </message>
    <message>
        <source>Registration filters its source with the preset's defaults (the paper's: τ = median ρ, 10 m crop, density 0.2 m × 3) unless the Registration panel is set to use these.</source>
        <translation>除非在配准面板中设置使用这些设置，配准会用预设的默认值过滤源（论文的默认值：τ = ρ 中位数、10 米裁剪、密度 0.2 米 × 3）。</translation>
    </message>
    <message>
        <source>%L1 × %L2 × %L3 m</source>
        <translation>%L1 × %L2 × %L3 米</translation>
    </message>
</context>
<context>
    <name>mrc::studio::HeadsetLauncher</name>
    <message>
        <source>Headset: mrcompare-xr did not start (%1)</source>
        <translation>头显：mrcompare-xr 未能启动（%1）</translation>
    </message>
    <message>
        <source>the headset process crashed; the studio goes on</source>
        <translation>头显进程已崩溃；工作室继续运行</translation>
    </message>
    <message>
        <source>the session ended</source>
        <translation>会话已结束</translation>
    </message>
    <message>
        <source>mrcompare-xr exited with status %1</source>
        <translation>mrcompare-xr 以状态 %1 退出</translation>
    </message>
    <message>
        <source>Headset: ended: %1</source>
        <translation>头显：已结束：%1</translation>
    </message>
    <message>
        <source>Headset: mrcompare-xr is not installed beside the studio</source>
        <translation>头显：工作室旁未安装 mrcompare-xr</translation>
    </message>
    <message>
        <source>Headset: looking for the runtime and the headset...</source>
        <translation>头显：正在查找运行时和头显...</translation>
    </message>
    <message>
        <source>Headset: running (%1)</source>
        <translation>头显：运行中（%1）</translation>
    </message>
    <message>
        <source>no line to the headset session (%1): it runs without one</source>
        <translation>无法连接头显会话（%1）：会话将在无连接的情况下运行</translation>
    </message>
    <message>
        <source>Headset: waiting for the headset (put it on)</source>
        <translation>头显：正在等待头显（请戴上）</translation>
    </message>
</context>
<context>
    <name>mrc::studio::MainWindow</name>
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
        <source>Picked: %1</source>
        <translation>已拾取：%1</translation>
    </message>
    <message>
        <source>Reloading %1...</source>
        <translation>正在重新加载 %1...</translation>
    </message>
    <message>
        <source>valid</source>
        <translation>有效</translation>
    </message>
    <message>
        <source>invalid</source>
        <translation>无效</translation>
    </message>
    <message>
        <source>Apply registration %1</source>
        <translation>应用配准 %1</translation>
    </message>
    <message>
        <source>Open a project</source>
        <translation>打开项目</translation>
    </message>
    <message>
        <source>MR-Compare projects (*.mrcproj)</source>
        <translation>MR-Compare 项目 (*.mrcproj)</translation>
    </message>
    <message>
        <source>Save the project</source>
        <translation>保存项目</translation>
    </message>
    <message>
        <source>Select the asset to place first</source>
        <translation>请先选择要放置的资源</translation>
    </message>
    <message>
        <source>Import a transform</source>
        <translation>导入变换</translation>
    </message>
    <message>
        <source>Transforms (*.json *.txt);;All files (*)</source>
        <translation>变换 (*.json *.txt);;所有文件 (*)</translation>
    </message>
    <message>
        <source>&amp;Import transform for the selected asset...</source>
        <translation>为所选资源导入变换(&amp;I)...</translation>
    </message>
    <message>
        <source>Open &amp;project...</source>
        <translation>打开项目(&amp;P)...</translation>
    </message>
    <message>
        <source>&amp;Save project</source>
        <translation>保存项目(&amp;S)</translation>
    </message>
    <message>
        <source>Save project &amp;as...</source>
        <translation>项目另存为(&amp;A)...</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <source>Manual alignment</source>
        <translation>手动对齐</translation>
    </message>
    <message>
        <source>Registration</source>
        <translation>配准</translation>
    </message>
    <message>
        <source>Import transform</source>
        <translation>导入变换</translation>
    </message>
    <message>
        <source>Placed %1 by %2</source>
        <translation>已按 %2 放置 %1</translation>
    </message>
    <message>
        <source>Writing the report...</source>
        <translation>正在生成报告...</translation>
    </message>
    <message>
        <source>Report: %1</source>
        <translation>报告：%1</translation>
    </message>
    <message>
        <source>Report written: %1%2</source>
        <translation>报告已写入：%1%2</translation>
    </message>
    <message>
        <source>Write the report</source>
        <translation>生成报告</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Export the transform</source>
        <translation>导出变换</translation>
    </message>
    <message>
        <source>Registration result (*.json)</source>
        <translation>配准结果 (*.json)</translation>
    </message>
    <message>
        <source>Also write the source moved into the scan's frame (PLY)?</source>
        <translation>同时写出已移入扫描坐标系的源（PLY）？</translation>
    </message>
    <message>
        <source>Exported: %1</source>
        <translation>已导出：%1</translation>
    </message>
    <message numerus="yes">
        <source>Exported %n file(s)</source>
        <translation>
            <numerusform>已导出 %n 个文件</numerusform></translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>未命名</translation>
    </message>
    <message>
        <source>%1%2 — MR-Compare Studio</source>
        <translation>%1%2 — MR-Compare 工作室</translation>
    </message>
    <message>
        <source>Saved the project %1</source>
        <translation>项目 %1 已保存</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>已保存 %1</translation>
    </message>
    <message>
        <source>Error: a project opens into an empty window</source>
        <translation>错误：项目只能在空窗口中打开</translation>
    </message>
    <message numerus="yes">
        <source>%n asset(s) of the project could not be opened; its registrations are left out.</source>
        <translation>
            <numerusform>项目中有 %n 个资源无法打开；其配准结果已略去。</numerusform></translation>
    </message>
    <message>
        <source>Opened the project %1</source>
        <translation>已打开项目 %1</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>自动保存失败：%1</translation>
    </message>
    <message>
        <source>Recovered the session autosaved in %1; save it as a project to keep it.</source>
        <translation>已恢复自动保存在 %1 的会话；请将其另存为项目以保留。</translation>
    </message>
    <message>
        <source>doubtful</source>
        <translation>存疑</translation>
    </message>
    <message>
        <source>Some files of this project now read into the world frame differently (units or up axis); their placements and registrations were converted to match.</source>
        <translation>此项目中的部分文件现在以不同方式读入世界坐标系（单位或向上轴）；其放置和配准已相应转换。</translation>
    </message>
    <message>
        <source>Main toolbar</source>
        <translation>主工具栏</translation>
    </message>
    <message>
        <source>&amp;Panels</source>
        <translation>面板(&amp;P)</translation>
    </message>
    <message>
        <source>Register</source>
        <translation>配准</translation>
    </message>
    <message>
        <source>Register the chosen source to the chosen target (Registration panel)</source>
        <translation>将所选源配准到所选目标（配准面板）</translation>
    </message>
    <message>
        <source>Report</source>
        <translation>报告</translation>
    </message>
    <message>
        <source>Write a PDF report of the selected (or last) registration</source>
        <translation>为所选（或最后一次）配准生成 PDF 报告</translation>
    </message>
    <message>
        <source>Report written to %1</source>
        <translation>报告已写入 %1</translation>
    </message>
    <message>
        <source>No PDF viewer could be started; the report is at %1</source>
        <translation>无法启动 PDF 查看器；报告位于 %1</translation>
    </message>
    <message>
        <source>Remove %1</source>
        <translation>移除 %1</translation>
    </message>
    <message>
        <source>Removed %1 from the scene (Edit &gt; Undo brings it back)</source>
        <translation>已从场景中移除 %1（编辑 &gt; 撤销可恢复）</translation>
    </message>
    <message>
        <source>Put %1 back into the scene</source>
        <translation>已将 %1 放回场景</translation>
    </message>
    <message>
        <source>Register first: the report is of a registration</source>
        <translation>请先配准：报告针对一次配准</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>未保存的更改</translation>
    </message>
    <message>
        <source>This session has changes that are in no project. Save them as a project?</source>
        <translation>此会话有尚未保存到任何项目的更改。是否另存为项目？</translation>
    </message>
    <message>
        <source>Save the changes to %1?</source>
        <translation>保存对 %1 的更改？</translation>
    </message>
    <message>
        <source>No documentation viewer could be started; the documentation is in %1</source>
        <translation>无法启动文档查看器；文档位于 %1</translation>
    </message>
    <message>
        <source>the source tree's docs/ folder</source>
        <translation>源代码树的 docs/ 文件夹</translation>
    </message>
    <message>
        <source>&amp;Documentation</source>
        <translation>文档(&amp;D)</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <source>The studio: panels, registration, export</source>
        <translation>工作室：面板、配准、导出</translation>
    </message>
    <message>
        <source>World frame, units and up axes of every format</source>
        <translation>世界坐标系、各格式的单位与向上轴</translation>
    </message>
    <message>
        <source>The registration result document</source>
        <translation>配准结果文档</translation>
    </message>
    <message>
        <source>The registration report</source>
        <translation>配准报告</translation>
    </message>
    <message>
        <source>Benchmarks and their figures</source>
        <translation>基准测试及其数据</translation>
    </message>
    <message>
        <source>&lt;b&gt;MR-Compare Studio %1&lt;/b&gt;&lt;br&gt;Compare 3D reconstructions (3D Gaussian splats, meshes) with a scan of the room they came from: register them, inspect the result, export the transform for the headset.</source>
        <translation>&lt;b&gt;MR-Compare Studio %1&lt;/b&gt;&lt;br&gt;将三维重建（三维高斯点、网格）与其来源房间的扫描进行比较：配准、检查结果、为头显导出变换。</translation>
    </message>
    <message>
        <source>The documentation was not found beside the program.</source>
        <translation>未在程序旁找到文档。</translation>
    </message>
    <message>
        <source>Command line: &lt;tt&gt;mrcompare --help&lt;/tt&gt;. Built with Qt %1, VTK, PCL, OpenCV and assimp.</source>
        <translation>命令行：&lt;tt&gt;mrcompare --help&lt;/tt&gt;。基于 Qt %1、VTK、PCL、OpenCV 和 assimp 构建。</translation>
    </message>
    <message>
        <source>Point (%L1, %L2, %L3) m in the world frame</source>
        <translation>世界坐标系中的点 (%L1, %L2, %L3) 米</translation>
    </message>
    <message>
        <source>Filter change</source>
        <translation>过滤器更改</translation>
    </message>
    <message>
        <source>Stop headset</source>
        <translation>停止头显</translation>
    </message>
    <message>
        <source>Open in headset</source>
        <translation>在头显中打开</translation>
    </message>
    <message>
        <source>End the headset session</source>
        <translation>结束头显会话</translation>
    </message>
    <message>
        <source>Show the registered reconstructions over the room in the headset, with the 3D Slider</source>
        <translation>在头显中将已配准的重建叠加在房间上显示，并带有 3D 滑块</translation>
    </message>
    <message>
        <source>Headset: ending the session...</source>
        <translation>头显：正在结束会话...</translation>
    </message>
    <message>
        <source>Open a reconstruction and its scan, and register them, before opening the headset</source>
        <translation>打开头显前，请先打开重建及其扫描并进行配准</translation>
    </message>
    <message>
        <source>mrcompare-xr is not installed beside the studio (%1).</source>
        <translation>工作室旁未安装 mrcompare-xr（%1）。</translation>
    </message>
    <message>
        <source>No OpenXR runtime is active. Runtimes that work: Meta Quest Link on Windows (with its developer runtime features and passthrough over Link on), WiVRn or Monado on Linux, SteamVR (without passthrough).

Open the session in MR-Compare's headset simulator instead?</source>
        <translation>没有活动的 OpenXR 运行时。可用的运行时：Windows 上的 Meta Quest Link（需开启开发者运行时功能和通过 Link 的透视），Linux 上的 WiVRn 或 Monado，SteamVR（无透视）。

改为在 MR-Compare 的头显模拟器中打开会话？</translation>
    </message>
    <message>
        <source>Headset: no OpenXR runtime is active</source>
        <translation>头显：没有活动的 OpenXR 运行时</translation>
    </message>
    <message>
        <source>S&amp;tudy</source>
        <translation>研究(&amp;T)</translation>
    </message>
    <message>
        <source>Study and &amp;experimenter console...</source>
        <translation>研究与实验员控制台(&amp;E)...</translation>
    </message>
    <message>
        <source>&amp;Evaluate against images of the room...</source>
        <translation>与房间图像对比评估(&amp;E)...</translation>
    </message>
    <message>
        <source>Capture evaluation &amp;viewpoint</source>
        <translation>采集评估视点(&amp;V)</translation>
    </message>
    <message>
        <source>Record the headset's view for the objective evaluation and show the room alone for a moment: take the headset's screenshot then (the right grip does the same)</source>
        <translation>记录头显的视图用于客观评估，并短暂只显示房间：此时用头显截图（右手握持键效果相同）</translation>
    </message>
    <message>
        <source>Headset: %1: the room alone for a moment - take the headset's screenshot now</source>
        <translation>头显：%1：短暂只显示房间 - 现在用头显截图</translation>
    </message>
    <message>
        <source>Headset: %1 recorded in %2</source>
        <translation>头显：%1 已记录到 %2</translation>
    </message>
    <message>
        <source>Registration %1 (%2): %3, fitness %L4 %, RMSE %L5 cm, %L6 s</source>
        <translation>配准 %1（%2）：%3，吻合度 %L4 %，RMSE %L5 厘米，%L6 秒</translation>
    </message>
    <message>
        <source>Headset: %1 recorded, but the head moved %L2 cm during it: take it again</source>
        <translation>头显：%1 已记录，但期间头部移动了 %L2 厘米：请重新采集</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>撤销</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>重做</translation>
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
    <message>
        <source>Source filters (the reconstruction)</source>
        <translation>源过滤器（重建）</translation>
    </message>
    <message>
        <source>Target filters (the scan)</source>
        <translation>目标过滤器（扫描）</translation>
    </message>
    <message>
        <source>Features and matching</source>
        <translation>特征与匹配</translation>
    </message>
    <message>
        <source>Fine stage</source>
        <translation>精配准</translation>
    </message>
    <message>
        <source>Sampling and verdict</source>
        <translation>采样与判定</translation>
    </message>
    <message>
        <source>Use these filters</source>
        <translation>使用这些过滤器</translation>
    </message>
    <message>
        <source>auto</source>
        <translation>自动</translation>
    </message>
    <message>
        <source>Crop radius</source>
        <translation>裁剪半径</translation>
    </message>
    <message>
        <source>Density cell</source>
        <translation>密度单元</translation>
    </message>
    <message>
        <source>Density min points</source>
        <translation>密度最少点数</translation>
    </message>
    <message>
        <source>Tau</source>
        <translation>τ</translation>
    </message>
    <message>
        <source>Min opacity</source>
        <translation>最小不透明度</translation>
    </message>
    <message>
        <source>Mesh surface samples</source>
        <translation>网格表面采样数</translation>
    </message>
    <message>
        <source>Density</source>
        <translation>密度过滤</translation>
    </message>
    <message>
        <source>Voxel</source>
        <translation>体素</translation>
    </message>
    <message>
        <source>Normal radius</source>
        <translation>法线半径</translation>
    </message>
    <message>
        <source>Fpfh radius</source>
        <translation>FPFH 半径</translation>
    </message>
    <message>
        <source>Mutual</source>
        <translation>互为最近</translation>
    </message>
    <message>
        <source>Min mutual matches</source>
        <translation>最少互为最近匹配数</translation>
    </message>
    <message>
        <source>One way when unreliable</source>
        <translation>不可靠时用单向匹配</translation>
    </message>
    <message>
        <source>Ratio</source>
        <translation>比率检验</translation>
    </message>
    <message>
        <source>Max keypoints</source>
        <translation>最多关键点数</translation>
    </message>
    <message>
        <source>Max correspondences</source>
        <translation>最多对应数</translation>
    </message>
    <message>
        <source>Noise bound</source>
        <translation>噪声界限</translation>
    </message>
    <message>
        <source>Max clique time</source>
        <translation>最大团搜索时间</translation>
    </message>
    <message>
        <source>Estimate scale</source>
        <translation>估计尺度</translation>
    </message>
    <message>
        <source>Min inliers</source>
        <translation>最少内点数</translation>
    </message>
    <message>
        <source>Compatibility</source>
        <translation>相容性</translation>
    </message>
    <message>
        <source>Pivots</source>
        <translation>枢轴数</translation>
    </message>
    <message>
        <source>Inlier threshold</source>
        <translation>内点阈值</translation>
    </message>
    <message>
        <source>Iterations</source>
        <translation>迭代次数</translation>
    </message>
    <message>
        <source>Inlier distance</source>
        <translation>内点距离</translation>
    </message>
    <message>
        <source>Min sample distance</source>
        <translation>最小采样距离</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>随机种子</translation>
    </message>
    <message>
        <source>Max correspondence</source>
        <translation>最大对应距离</translation>
    </message>
    <message>
        <source>Voxel resolution</source>
        <translation>体素分辨率</translation>
    </message>
    <message>
        <source>Covariance neighbours</source>
        <translation>协方差邻点数</translation>
    </message>
    <message>
        <source>Max iterations</source>
        <translation>最大迭代次数</translation>
    </message>
    <message>
        <source>Fine voxel</source>
        <translation>精配准体素</translation>
    </message>
    <message>
        <source>Fitness distance</source>
        <translation>适配距离</translation>
    </message>
    <message>
        <source>Shift search</source>
        <translation>平移搜索</translation>
    </message>
    <message>
        <source>Max profile shift</source>
        <translation>最大剖面平移</translation>
    </message>
    <message>
        <source>Try turns</source>
        <translation>尝试旋转</translation>
    </message>
    <message>
        <source>Min fitness</source>
        <translation>最低适配度</translation>
    </message>
    <message>
        <source>Verdict: the search for a better place</source>
        <translation>判定：寻找更好的位置</translation>
    </message>
    <message>
        <source>Verdict: turned placements</source>
        <translation>判定：旋转后的位姿</translation>
    </message>
    <message>
        <source>Up</source>
        <translation>向上轴</translation>
    </message>
    <message>
        <source>Units</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>Axes</source>
        <translation>坐标轴</translation>
    </message>
    <message>
        <source>Unity axes</source>
        <translation>Unity 坐标轴</translation>
    </message>
</context>
<context>
    <name>mrc::studio::PlanEditor</name>
    <message>
        <source>A room's project</source>
        <translation>房间的项目</translation>
    </message>
    <message>
        <source>MR-Compare projects (*.mrcproj)</source>
        <translation>MR-Compare 项目 (*.mrcproj)</translation>
    </message>
    <message>
        <source>Order file</source>
        <translation>顺序文件</translation>
    </message>
    <message>
        <source>CSV (*.csv *.txt)</source>
        <translation>CSV (*.csv *.txt)</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>名称</translation>
    </message>
    <message>
        <source>Conditions</source>
        <translation>条件</translation>
    </message>
    <message>
        <source>Rooms</source>
        <translation>房间</translation>
    </message>
    <message>
        <source>Participants</source>
        <translation>参与者</translation>
    </message>
    <message>
        <source>Order</source>
        <translation>顺序</translation>
    </message>
    <message>
        <source>Questionnaires</source>
        <translation>问卷</translation>
    </message>
    <message>
        <source>the methods compared, comma-separated: splatfacto, mcmc, postshot</source>
        <translation>所比较的方法，以逗号分隔：splatfacto, mcmc, postshot</translation>
    </message>
    <message>
        <source>From the open project</source>
        <translation>来自打开的项目</translation>
    </message>
    <message>
        <source>One condition per reconstruction of the open project, named after its file</source>
        <translation>打开的项目中每个重建对应一个条件，以其文件命名</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>房间</translation>
    </message>
    <message>
        <source>Project (its assets are the conditions' reconstructions)</source>
        <translation>项目（其资源即各条件的重建）</translation>
    </message>
    <message>
        <source>Add the open project</source>
        <translation>添加打开的项目</translation>
    </message>
    <message>
        <source>Add a project...</source>
        <translation>添加项目...</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>移除</translation>
    </message>
    <message>
        <source>Latin square (the paper's)</source>
        <translation>拉丁方（论文所用）</translation>
    </message>
    <message>
        <source>Williams design (balanced for carry-over)</source>
        <translation>Williams 设计（平衡遗留效应）</translation>
    </message>
    <message>
        <source>From an order file</source>
        <translation>来自顺序文件</translation>
    </message>
    <message>
        <source>CSV: participant,room,conditions (names, or letters such as ABECD)</source>
        <translation>CSV：参与者,房间,条件（名称，或 ABECD 这样的字母）</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>浏览...</translation>
    </message>
    <message>
        <source>Visual consistency (8 items, 7 points, per reconstruction)</source>
        <translation>视觉一致性（8 题，7 级，每个重建）</translation>
    </message>
    <message>
        <source>Perceived alignment (4 items, 5 points, per reconstruction)</source>
        <translation>感知对齐（4 题，5 级，每个重建）</translation>
    </message>
    <message>
        <source>NASA-TLX after each room</source>
        <translation>每个房间后的 NASA-TLX</translation>
    </message>
    <message>
        <source>with the 15 pairwise weights</source>
        <translation>含 15 项两两比较权重</translation>
    </message>
    <message>
        <source>SSQ after each room (16 items, 0-3)</source>
        <translation>每个房间后的 SSQ（16 题，0-3）</translation>
    </message>
    <message>
        <source>UMUX-LITE after each room</source>
        <translation>每个房间后的 UMUX-LITE</translation>
    </message>
    <message>
        <source>The participant also rates the reconstructions in the headset (else the experimenter enters them)</source>
        <translation>参与者也在头显中为重建评分（否则由实验员录入）</translation>
    </message>
    <message>
        <source>Preview orders</source>
        <translation>预览顺序</translation>
    </message>
    <message>
        <source>Save as new study...</source>
        <translation>另存为新研究...</translation>
    </message>
    <message>
        <source>Apply to the open study</source>
        <translation>应用到打开的研究</translation>
    </message>
    <message>
        <source>Participants already in the study keep their orders; new ones get the design's next orders</source>
        <translation>研究中已有的参与者保留其顺序；新参与者获得设计中的后续顺序</translation>
    </message>
    <message>
        <source>Choose the order file</source>
        <translation>请选择顺序文件</translation>
    </message>
    <message>
        <source>Room %1</source>
        <translation>房间 %1</translation>
    </message>
</context>
<context>
    <name>mrc::studio::RegistrationPanel</name>
    <message>
        <source>Filtering</source>
        <translation>过滤中</translation>
    </message>
    <message>
        <source>Downsampling</source>
        <translation>降采样中</translation>
    </message>
    <message>
        <source>Computing features</source>
        <translation>计算特征中</translation>
    </message>
    <message>
        <source>Matching</source>
        <translation>匹配中</translation>
    </message>
    <message>
        <source>Coarse alignment</source>
        <translation>粗配准</translation>
    </message>
    <message>
        <source>Fine alignment</source>
        <translation>精配准</translation>
    </message>
    <message>
        <source>Residual map</source>
        <translation>残差图</translation>
    </message>
    <message>
        <source>Cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <source>Registration cancelled.</source>
        <translation>配准已取消。</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>失败：%1</translation>
    </message>
    <message>
        <source>Registration failed: %1</source>
        <translation>配准失败：%1</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>源</translation>
    </message>
    <message>
        <source>The reconstruction to move: splats, a mesh or points</source>
        <translation>要移动的重建：高斯点、网格或点云</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>目标</translation>
    </message>
    <message>
        <source>The scan of the room it is registered to</source>
        <translation>配准所依据的房间扫描</translation>
    </message>
    <message>
        <source>Preset</source>
        <translation>预设</translation>
    </message>
    <message>
        <source>Coarse</source>
        <translation>粗配准</translation>
    </message>
    <message>
        <source>TLS-clique (TEASER++-style)</source>
        <translation>TLS 团（TEASER++ 风格）</translation>
    </message>
    <message>
        <source>TurboClique</source>
        <translation>TurboClique 团</translation>
    </message>
    <message>
        <source>RANSAC</source>
        <translation>RANSAC 随机抽样</translation>
    </message>
    <message>
        <source>FGR</source>
        <translation>FGR 快速全局配准</translation>
    </message>
    <message>
        <source>None (start from the current pose)</source>
        <translation>无（从当前位姿开始）</translation>
    </message>
    <message>
        <source>Fine</source>
        <translation>精配准</translation>
    </message>
    <message>
        <source>VGICP</source>
        <translation>VGICP 体素化 GICP</translation>
    </message>
    <message>
        <source>GICP</source>
        <translation>GICP 广义 ICP</translation>
    </message>
    <message>
        <source>ICP (point to point)</source>
        <translation>ICP（点到点）</translation>
    </message>
    <message>
        <source>ICP (point to plane)</source>
        <translation>ICP（点到面）</translation>
    </message>
    <message>
        <source>None</source>
        <translation>无</translation>
    </message>
    <message>
        <source>Filter the source as the Filters panel shows</source>
        <translation>按过滤面板的设置过滤源</translation>
    </message>
    <message>
        <source>On: crop, box, density, opacity and τ as set in the Filters panel. Off: the preset's source filters (the paper's: 10 m crop, 0.2 m / 3 density, τ at the median)</source>
        <translation>开：裁剪、长方体、密度、不透明度和 τ 均按过滤面板设置。关：使用预设的源过滤（论文的：10 米裁剪、0.2 米 / 3 密度、τ 取中位数）</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>Run registration</source>
        <translation>运行配准</translation>
    </message>
    <message>
        <source>Refine from here</source>
        <translation>从此处精化</translation>
    </message>
    <message>
        <source>Only the fine stage, starting from the source's current placement</source>
        <translation>仅运行精配准阶段，从源的当前位置开始</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>#</source>
        <translation>序号</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>方法</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>时间 (秒)</translation>
    </message>
    <message>
        <source>Fitness</source>
        <translation>吻合度</translation>
    </message>
    <message>
        <source>RMSE (cm)</source>
        <translation>RMSE (厘米)</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>结论</translation>
    </message>
    <message>
        <source>Display</source>
        <translation>显示</translation>
    </message>
    <message>
        <source>Pose</source>
        <translation>位姿</translation>
    </message>
    <message>
        <source>Before</source>
        <translation>之前</translation>
    </message>
    <message>
        <source>Final</source>
        <translation>最终</translation>
    </message>
    <message>
        <source>Animate coarse ↔ final</source>
        <translation>动画显示粗配准 ↔ 最终</translation>
    </message>
    <message>
        <source>Contrasting colours (source orange, target blue)</source>
        <translation>对比色（源橙色，目标蓝色）</translation>
    </message>
    <message>
        <source>Residual map up to</source>
        <translation>残差图上限</translation>
    </message>
    <message>
        <source>Correspondences</source>
        <translation>对应关系</translation>
    </message>
    <message>
        <source>Share of the correspondences drawn</source>
        <translation>绘制的对应关系比例</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>导出</translation>
    </message>
    <message>
        <source>Anchored to</source>
        <translation>锚定于</translation>
    </message>
    <message>
        <source>Scan frame</source>
        <translation>扫描坐标系</translation>
    </message>
    <message>
        <source>Spatial anchor</source>
        <translation>空间锚点</translation>
    </message>
    <message>
        <source>Anchor name</source>
        <translation>锚点名称</translation>
    </message>
    <message>
        <source>Anchor UUID</source>
        <translation>锚点 UUID</translation>
    </message>
    <message>
        <source>Export transform...</source>
        <translation>导出变换...</translation>
    </message>
    <message>
        <source>Report...</source>
        <translation>报告...</translation>
    </message>
    <message>
        <source>Align by point pairs...</source>
        <translation>按点对对齐...</translation>
    </message>
    <message>
        <source>Open a reconstruction and a scan first.</source>
        <translation>请先打开一个重建和一个扫描。</translation>
    </message>
    <message>
        <source>Source and target are the same asset.</source>
        <translation>源和目标是同一个资源。</translation>
    </message>
    <message>
        <source>Registration parameters: %1</source>
        <translation>配准参数：%1</translation>
    </message>
    <message>
        <source>Starting...</source>
        <translation>正在启动...</translation>
    </message>
    <message>
        <source>Registering %1 to %2 (%3)</source>
        <translation>正在将 %1 配准到 %2（%3）</translation>
    </message>
    <message>
        <source>invalid</source>
        <translation>无效</translation>
    </message>
    <message>
        <source>valid</source>
        <translation>有效</translation>
    </message>
    <message>
        <source>valid, with warnings</source>
        <translation>有效，但有警告</translation>
    </message>
    <message>
        <source>No registration selected. Pick a source and a target and press Run.</source>
        <translation>未选择配准。请选择源和目标，然后点击运行。</translation>
    </message>
    <message>
        <source>✘ Registration failed</source>
        <translation>✘ 配准失败</translation>
    </message>
    <message>
        <source>⚠ Registered, with doubts</source>
        <translation>⚠ 已配准，但存疑</translation>
    </message>
    <message>
        <source>✔ Registered</source>
        <translation>✔ 已配准</translation>
    </message>
    <message>
        <source>3D Slider preview</source>
        <translation>3D 滑块预览</translation>
    </message>
    <message>
        <source>The target seen through a hemisphere in the source, as in the headset; drag the sphere's handles to move and size it</source>
        <translation>如同在头显中一样，通过源中的半球观察目标；拖动球体的手柄可移动并调整大小</translation>
    </message>
    <message>
        <source>Inverted</source>
        <translation>反转</translation>
    </message>
    <message>
        <source>to the nearest scan point</source>
        <translation>到最近的扫描点</translation>
    </message>
    <message>
        <source>to the scan's local plane</source>
        <translation>到扫描的局部平面</translation>
    </message>
    <message>
        <source>Nearest point: cloud-to-cloud distance (includes the scan's point spacing). Local plane: distance to the plane through the 8 nearest scan points</source>
        <translation>最近点：点云到点云的距离（包含扫描的点间距）。局部平面：到经过最近 8 个扫描点的平面的距离</translation>
    </message>
    <message>
        <source>Residuals: %1</source>
        <translation>残差：%1</translation>
    </message>
    <message>
        <source>max clique %L1 (exact)</source>
        <translation>最大团 %L1（精确）</translation>
    </message>
    <message>
        <source>max clique %L1 (the exact search hit its time budget: the best found)</source>
        <translation>最大团 %L1（精确搜索已用尽时间预算：为已找到的最佳）</translation>
    </message>
    <message>
        <source>Checking the result</source>
        <translation>正在检查结果</translation>
    </message>
    <message>
        <source>doubtful</source>
        <translation>存疑</translation>
    </message>
    <message>
        <source>⚠ Doubtful: the pose may be wrong</source>
        <translation>⚠ 存疑：位姿可能有误</translation>
    </message>
    <message>
        <source>The %L1 m radius crop left out %L2 of the source's %L3 points (%4 %)</source>
        <translation>%L1 米半径裁剪舍去了源的 %L3 个点中的 %L2 个（%4 %）</translation>
    </message>
    <message>
        <source>As placed (moved since)</source>
        <translation>当前放置（此后已移动）</translation>
    </message>
    <message>
        <source>Fitness: %L1 % of the fine stage's sample within %L2 cm of the scan, RMSE %L3 cm</source>
        <translation>适配度：精配准样本中 %L1 % 的点距扫描不超过 %L2 厘米，RMSE %L3 厘米</translation>
    </message>
    <message>
        <source>No result: no point of the fine stage's sample lies within %L1 cm of the scan</source>
        <translation>无结果：精配准样本中没有点距扫描在 %L1 厘米以内</translation>
    </message>
    <message>
        <source>Every source point: %L1 % within 1 cm, %L2 % within 2 cm, %L3 % within 5 cm (median %L4 cm)</source>
        <translation>全部源点：%L1 % 在 1 厘米内，%L2 % 在 2 厘米内，%L3 % 在 5 厘米内（中位数 %L4 厘米）</translation>
    </message>
    <message>
        <source>The median distance is beyond the fitness distance: the scan may be sparser than the source (LiDAR lines), or the pose off where the sample did not look</source>
        <translation>中位距离超过了适配距离：扫描可能比源更稀疏（激光雷达扫描线），或在样本未覆盖处位姿有误</translation>
    </message>
    <message>
        <source>Measuring the clouds' scale</source>
        <translation>正在测量点云尺度</translation>
    </message>
    <message>
        <source>auto: the paper's settings scaled to the data (a room keeps them); paper-realworld: the paper's settings for headset scans, never scaled; paper-replica: simulated scans; fast: coarser voxels; robust: larger noise bound and budgets</source>
        <translation>auto：按数据缩放的论文设置（房间保持原值）；paper-realworld：论文针对头显扫描的设置，从不缩放；paper-replica：模拟扫描；fast：更粗的体素；robust：更大的噪声界限和预算</translation>
    </message>
    <message>
        <source>Keep these lengths</source>
        <translation>保留这些长度</translation>
    </message>
    <message>
        <source>Put the selected run's lengths into the parameters, where they stay as set: later runs no longer scale them</source>
        <translation>将所选运行的长度写入参数并固定：之后的运行不再缩放它们</translation>
    </message>
    <message>
        <source>Attempt %1 (%2): %3, fitness %L4 %%5</source>
        <translation>尝试 %1（%2）：%3，拟合度 %L4 %%5</translation>
    </message>
    <message>
        <source> — the result</source>
        <translation> — 即结果</translation>
    </message>
    <message>
        <source>Scale: %1
Lengths used: voxel %L2 m, normals %L3 m, FPFH %L4 m, noise bound %L5 m, fine voxel %L6 m, fitness within %L7 m</source>
        <translation>尺度：%1
使用的长度：体素 %L2 m，法线 %L3 m，FPFH %L4 m，噪声界限 %L5 m，精配准体素 %L6 m，拟合距离 %L7 m</translation>
    </message>
    <message>
        <source>as set</source>
        <translation>按设置</translation>
    </message>
    <message>
        <source>The lengths of run %1 are kept: %2</source>
        <translation>已保留运行 %1 的长度：%2</translation>
    </message>
    <message>
        <source>Done in %L1 s</source>
        <translation>用时 %L1 秒完成</translation>
    </message>
    <message>
        <source>%1 in %L2 s · %L3 → %L4 source points, %L5 → %L6 scan points · %L7 correspondences, %L8 coarse inliers
rotation (w x y z) %L9 %L10 %L11 %L12 · translation %L13 %L14 %L15 m</source>
        <translation>%1，用时 %L2 秒 · 源点 %L3 → %L4，扫描点 %L5 → %L6 · %L7 个对应关系，%L8 个粗配准内点
旋转 (w x y z) %L9 %L10 %L11 %L12 · 平移 %L13 %L14 %L15 米</translation>
    </message>
</context>
<context>
    <name>mrc::studio::ResidualHistogram</name>
    <message>
        <source>No residuals</source>
        <translation>无残差</translation>
    </message>
    <message>
        <source>%L1 cm</source>
        <translation>%L1 厘米</translation>
    </message>
    <message>
        <source>≥ %L1 cm</source>
        <translation>≥ %L1 厘米</translation>
    </message>
</context>
<context>
    <name>mrc::studio::ResultView</name>
    <message>
        <source>cm</source>
        <translation>厘米</translation>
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
    <message>
        <source>Remove from the scene</source>
        <translation>从场景中移除</translation>
    </message>
</context>
<context>
    <name>mrc::studio::StudyWindow</name>
    <message>
        <source>Open study</source>
        <translation>打开研究</translation>
    </message>
    <message>
        <source>MR-Compare studies (*.mrcstudy)</source>
        <translation>MR-Compare 研究 (*.mrcstudy)</translation>
    </message>
    <message>
        <source>Export the study as CSV into</source>
        <translation>将研究导出为 CSV 到</translation>
    </message>
    <message>
        <source>New study</source>
        <translation>新研究</translation>
    </message>
    <message>
        <source>Study %1 - MR-Compare Studio</source>
        <translation>研究 %1 - MR-Compare Studio</translation>
    </message>
    <message>
        <source>Study - MR-Compare Studio</source>
        <translation>研究 - MR-Compare Studio</translation>
    </message>
    <message>
        <source>Study file: %1</source>
        <translation>研究文件：%1</translation>
    </message>
    <message>
        <source>No study open: plan one (and save it as a new study), or open one</source>
        <translation>未打开研究：请规划一个（并另存为新研究），或打开一个</translation>
    </message>
    <message>
        <source>Open study...</source>
        <translation>打开研究...</translation>
    </message>
    <message>
        <source>Export CSV...</source>
        <translation>导出 CSV...</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>计划</translation>
    </message>
    <message>
        <source>Experimenter console</source>
        <translation>实验员控制台</translation>
    </message>
    <message>
        <source>The study was not opened: %1</source>
        <translation>未打开研究：%1</translation>
    </message>
    <message>
        <source>Opened %1: %2 participants, %3 answers so far</source>
        <translation>已打开 %1：%2 名参与者，目前 %3 个回答</translation>
    </message>
    <message>
        <source>The study was not made: %1</source>
        <translation>未创建研究：%1</translation>
    </message>
    <message>
        <source>The plan was not changed: %1</source>
        <translation>计划未更改：%1</translation>
    </message>
    <message>
        <source>The plan is changed: %1 participants</source>
        <translation>计划已更改：%1 名参与者</translation>
    </message>
    <message>
        <source>Exported %1 CSV files to %2</source>
        <translation>已将 %1 个 CSV 文件导出到 %2</translation>
    </message>
    <message>
        <source>Nothing was exported: %1</source>
        <translation>未导出任何内容：%1</translation>
    </message>
    <message>
        <source>Study report</source>
        <translation>研究报告</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Report...</source>
        <translation>报告...</translation>
    </message>
    <message>
        <source>No report was written: %1</source>
        <translation>未写入报告：%1</translation>
    </message>
    <message>
        <source>Report written: %1 (%2 of %3 models fitted%4; the page and its figures: %5)</source>
        <translation>报告已写入：%1（%3 个模型中拟合了 %2 个%4；页面及其图：%5）</translation>
    </message>
    <message>
        <source>, simulated data</source>
        <translation>，模拟数据</translation>
    </message>
    <message>
        <source>Writing the study report...</source>
        <translation>正在写入研究报告...</translation>
    </message>
</context>
<context>
    <name>mrc::studio::Units</name>
    <message>
        <source>m</source>
        <translation>米</translation>
    </message>
    <message>
        <source>cm</source>
        <translation>厘米</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>毫米</translation>
    </message>
    <message>
        <source>px</source>
        <translation>像素</translation>
    </message>
    <message>
        <source>s</source>
        <translation>秒</translation>
    </message>
    <message>
        <source>deg</source>
        <translation>°</translation>
    </message>
</context>
</TS>