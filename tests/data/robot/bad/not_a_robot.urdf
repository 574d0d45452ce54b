<?xml version="1.0"?>
<!-- an XML file that is no URDF -->
<scene name="table"/>
