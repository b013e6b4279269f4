<launch>
  <!-- The sketch page: ril_interpreter_node (namespace ril) and sketch_server on loopback.
       Open the URL sketch_server logs (default http://127.0.0.1:8765/). -->
  <arg name="host" default="127.0.0.1"/>
  <arg name="port" default="8765"/>
  <group ns="ril">
    <node pkg="ril_interpreter" type="ril_interpreter_node" name="interpreter" output="screen"/>
  </group>
  <node pkg="ril_interpreter" type="sketch_server" name="sketch_server" output="screen">
    <param name="host" value="$(arg host)"/>
    <param name="port" value="$(arg port)"/>
  </node>
</launch>
