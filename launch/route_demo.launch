<launch>
  <!-- The route demo (README.md, first command). For now the interpreter stage of the stack:
       the interpreter node reads the route that the client publishes on /ril/route, the
       client prints the symbolic script and writes the topological map (DOT, PNG, SVG).
       The simulator, anchoring and planner nodes join this file in later issues. -->
  <arg name="route" default="$(dirname)/../worlds/routes/fig2_townhall_to_railway.ril"
       doc="route file, RIL or controlled English"/>
  <arg name="output_dir" default="$(dirname)/../output/demo" doc="where the results go"/>
  <arg name="lexicon" default="$(find ril_interpreter)/config/lexicon.yaml"/>

  <group ns="ril">
    <node pkg="ril_interpreter" type="ril_interpreter_node" name="interpreter" output="screen">
      <param name="lexicon" value="$(arg lexicon)"/>
    </node>
    <node pkg="ril_interpreter" type="route_client_node" name="route_client" output="screen"
          required="true">
      <param name="route_file" value="$(arg route)"/>
      <param name="output_dir" value="$(arg output_dir)"/>
    </node>
  </group>
</launch>
