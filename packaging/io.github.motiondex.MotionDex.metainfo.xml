<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-FileCopyrightText: 2026 MotionDex developers -->
<!-- SPDX-License-Identifier: MIT -->
<!-- AppStream metadata for software centres; installed to /usr/share/metainfo.
     Check with: appstreamcli validate (tests/packaging runs it). -->
<component type="desktop-application">
  <id>io.github.motiondex.MotionDex</id>
  <metadata_license>MIT</metadata_license>
  <project_license>MIT</project_license>
  <name>MotionDex</name>
  <summary>Capture, label and search data-glove gestures and motion capture</summary>
  <developer_name>MotionDex developers</developer_name>
  <description>
    <p>
      MotionDex keeps libraries of motion takes – data-glove gestures and body motion capture –
      and finds the takes most like a new recording, live from a HID glove or from a file.
    </p>
    <ul>
      <li>Record takes from HID data gloves, or replay recorded ones</li>
      <li>Import delimited text (CSV, TSV), BVH, ASF/AMC, C3D, TRC and Xsens MVNX files</li>
      <li>Label takes and search the library for the most similar ones, with a verdict of match, uncertain or no match</li>
      <li>See how the search went and tune it on the library itself</li>
    </ul>
    <p>
      A command-line tool, motiondex-cli, builds and queries the same libraries.
    </p>
  </description>
  <launchable type="desktop-id">motiondex.desktop</launchable>
  <icon type="stock">motiondex</icon>
  <url type="homepage">https://github.com/motiondex/motiondex</url>
  <url type="bugtracker">https://github.com/motiondex/motiondex/issues</url>
  <url type="vcs-browser">https://github.com/motiondex/motiondex</url>
  <screenshots>
    <screenshot type="default">
      <caption>The library of takes</caption>
      <image>https://raw.githubusercontent.com/motiondex/motiondex/main/docs/screenshots/library.png</image>
    </screenshot>
    <screenshot>
      <caption>Recording from a glove and matching it live</caption>
      <image>https://raw.githubusercontent.com/motiondex/motiondex/main/docs/screenshots/record-and-match.png</image>
    </screenshot>
    <screenshot>
      <caption>The trace of a search through the index</caption>
      <image>https://raw.githubusercontent.com/motiondex/motiondex/main/docs/screenshots/traversal-trace.png</image>
    </screenshot>
    <screenshot>
      <caption>Tuning the search on the library</caption>
      <image>https://raw.githubusercontent.com/motiondex/motiondex/main/docs/screenshots/tuning.png</image>
    </screenshot>
  </screenshots>
  <categories>
    <category>Science</category>
    <category>DataVisualization</category>
  </categories>
  <keywords>
    <keyword>motion</keyword>
    <keyword>gesture</keyword>
    <keyword>glove</keyword>
    <keyword>mocap</keyword>
    <keyword>sign language</keyword>
  </keywords>
  <provides>
    <binary>motiondex</binary>
    <binary>motiondex-cli</binary>
    <mediatype>application/x-motiondex-library</mediatype>
    <!-- The gloves packaging/udev/70-motiondex-hid.rules opens: the
         Essential Reality P5 Glove. -->
    <modalias>usb:v0D7Fp0100d*</modalias>
  </provides>
  <supports>
    <control>pointing</control>
    <control>keyboard</control>
  </supports>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-17">
      <description>
        <p>First release, and the first Debian package.</p>
      </description>
    </release>
  </releases>
</component>
