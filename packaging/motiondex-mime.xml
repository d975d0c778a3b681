<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-FileCopyrightText: 2026 MotionDex developers -->
<!-- SPDX-License-Identifier: MIT -->
<!-- MIME types for the files MotionDex opens that shared-mime-info does not
     define (Debian 12's freedesktop.org.xml has text/csv and
     text/tab-separated-values, which motiondex.desktop names, and none of
     these). Installed to /usr/share/mime/packages/motiondex.xml; the
     shared-mime-info trigger rebuilds the cache. The readers are in
     core/readers/ (TRC and MVNX are being added there). -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-motiondex-library">
    <comment>MotionDex library</comment>
    <!-- A library is one SQLite file. -->
    <sub-class-of type="application/vnd.sqlite3"/>
    <glob pattern="*.motiondex"/>
  </mime-type>
  <mime-type type="application/x-bvh">
    <comment>Biovision hierarchy motion capture</comment>
    <acronym>BVH</acronym>
    <expanded-acronym>Biovision Hierarchy</expanded-acronym>
    <sub-class-of type="text/plain"/>
    <glob pattern="*.bvh"/>
    <magic priority="50">
      <match type="string" value="HIERARCHY" offset="0"/>
    </magic>
  </mime-type>
  <mime-type type="application/x-amc">
    <comment>Acclaim motion capture data</comment>
    <acronym>AMC</acronym>
    <expanded-acronym>Acclaim Motion Capture</expanded-acronym>
    <sub-class-of type="text/plain"/>
    <!-- Only the motion file: the skeleton's .asf clashes with Microsoft's
         Advanced Systems Format (application/vnd.ms-asf), and MotionDex opens
         the .amc and finds its .asf beside it. -->
    <glob pattern="*.amc"/>
  </mime-type>
  <mime-type type="application/x-c3d">
    <comment>C3D biomechanics data</comment>
    <acronym>C3D</acronym>
    <expanded-acronym>Coordinate 3D</expanded-acronym>
    <glob pattern="*.c3d"/>
  </mime-type>
  <mime-type type="application/x-trc">
    <comment>Track row column marker data</comment>
    <acronym>TRC</acronym>
    <expanded-acronym>Track Row Column</expanded-acronym>
    <sub-class-of type="text/plain"/>
    <glob pattern="*.trc"/>
    <magic priority="50">
      <match type="string" value="PathFileType" offset="0"/>
    </magic>
  </mime-type>
  <mime-type type="application/x-mvnx">
    <comment>Xsens MVN motion capture</comment>
    <acronym>MVNX</acronym>
    <expanded-acronym>Xsens MVN XML</expanded-acronym>
    <sub-class-of type="application/xml"/>
    <glob pattern="*.mvnx"/>
    <root-XML namespaceURI="http://www.xsens.com/mvn/mvnx" localName="mvnx"/>
  </mime-type>
</mime-info>
