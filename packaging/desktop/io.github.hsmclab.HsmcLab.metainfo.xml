<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.hsmclab.HsmcLab</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <name>HSMC Lab</name>
  <summary>Learn and tune sliding mode control of under-actuated machines</summary>
  <description>
    <p>
      HSMC Lab is an interactive laboratory for hierarchical robust sliding mode control (HRSMC)
      and its fuzzy variant (HRFSMC). It runs the Pendubot or the cart double inverted pendulum
      under both controllers side by side, on two copies of the plant with the same disturbance,
      and lets you change every gain, the fuzzy membership functions and k1 while the run goes on.
    </p>
    <ul>
      <li>Live plots of angles, control effort and sliding surfaces, with an animation of each plant</li>
      <li>Presets, including the paper's cases, that students can open and share</li>
      <li>Export of figures to PNG, SVG and PDF and of traces to CSV</li>
      <li>A command-line tool for headless runs and batch studies</li>
    </ul>
  </description>
  <launchable type="desktop-id">io.github.hsmclab.HsmcLab.desktop</launchable>
  <provides>
    <binary>hsmc-lab</binary>
    <binary>hsmc-cli</binary>
  </provides>
  <categories>
    <category>Education</category>
    <category>Science</category>
  </categories>
  <url type="homepage">https://github.com/hsmclab/hsmc-lab</url>
  <developer_name>HSMC Lab developers</developer_name>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-13">
      <description>
        <p>First release: HRSMC and HRFSMC on the Pendubot and the cart double inverted pendulum.</p>
      </description>
    </release>
  </releases>
</component>
