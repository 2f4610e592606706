<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-mrcompare-project">
    <comment>MR-Compare Studio project</comment>
    <comment xml:lang="de">MR-Compare-Studio-Projekt</comment>
    <comment xml:lang="zh_CN">MR-Compare Studio 项目</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.mrcproj"/>
    <icon name="org.mrcompare.Studio"/>
  </mime-type>
  <mime-type type="application/x-mrcompare-study">
    <comment>MR-Compare Studio study</comment>
    <comment xml:lang="de">MR-Compare-Studio-Studie</comment>
    <comment xml:lang="zh_CN">MR-Compare Studio 研究</comment>
    <sub-class-of type="application/vnd.sqlite3"/>
    <glob pattern="*.mrcstudy"/>
    <icon name="org.mrcompare.Studio"/>
  </mime-type>
</mime-info>
