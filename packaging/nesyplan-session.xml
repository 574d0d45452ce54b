<?xml version="1.0" encoding="UTF-8"?>
<!-- shared-mime-info: NeSyPlan session files (docs/session.md), opened by nesyplan-operator. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-nesyplan-session">
    <comment>NeSyPlan session</comment>
    <comment xml:lang="ko">NeSyPlan 세션</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="nesyplan"/>
    <glob pattern="*.nesy"/>
    <!-- Every session file starts with {"format": "nesyplan-session", ...}. -->
    <magic priority="60">
      <match type="string" value="&quot;nesyplan-session&quot;" offset="0:64"/>
    </magic>
  </mime-type>
</mime-info>
