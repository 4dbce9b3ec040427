<?xml version="1.0" encoding="UTF-8"?>
<!-- LightLab scene files for shared-mime-info. A scene is plain JSON with no
     key that marks it as LightLab's, so neither magic nor a bare *.json glob
     can tell it from other JSON: a scene is named NAME.lightlab.json. The
     longest matching glob wins, so this type beats application/json, and as
     a subclass of it every JSON editor is still offered. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-lightlab-scene">
    <comment>LightLab scene</comment>
    <sub-class-of type="application/json"/>
    <icon name="lightlab"/>
    <glob pattern="*.lightlab.json"/>
  </mime-type>
</mime-info>
