<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.mrcompare.Studio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>MR-Compare Studio</name>
  <summary>Compare 3D reconstructions with the room they came from</summary>
  <description>
    <p>
      MR-Compare Studio registers a 3D reconstruction (Gaussian splats from Nerfstudio, Scaniverse,
      Postshot or SuperSplat, or a mesh) to a depth scan of the room with centimetre accuracy,
      shows the result and its residuals, and exports the transform anchored to the room.
    </p>
    <p>
      In a tethered headset it shows the registered reconstruction over the live passthrough with a
      movable 3D Slider, runs user studies with questionnaires, and evaluates the visual
      consistency of reconstructions against images of the room.
    </p>
  </description>
  <launchable type="desktop-id">org.mrcompare.Studio.desktop</launchable>
  <provides>
    <binary>mrcompare-studio</binary>
    <binary>mrcompare</binary>
    <binary>mrcompare-xr</binary>
    <mediatype>application/x-mrcompare-project</mediatype>
    <mediatype>application/x-mrcompare-study</mediatype>
  </provides>
  <categories>
    <category>Graphics</category>
    <category>Science</category>
  </categories>
  <url type="homepage">https://example.org/mrcompare</url>
  <developer_name>MR-Compare Studio developers</developer_name>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-24"/>
  </releases>
</component>
