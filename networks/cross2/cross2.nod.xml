<?xml version="1.0" encoding="UTF-8"?>
<!-- 4-arm junction C with two-lane 200 m arms. -->
<nodes>
    <node id="C" x="0" y="0" type="priority"/>
    <node id="N" x="0" y="200" type="dead_end"/>
    <node id="E" x="200" y="0" type="dead_end"/>
    <node id="S" x="0" y="-200" type="dead_end"/>
    <node id="W" x="-200" y="0" type="dead_end"/>
</nodes>
