<?xml version="1.0"?>
<!-- Small building blocks: booleans, origins, shapes, inertials, links, joints. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:include filename="config.xacro"/>

  <!-- Set property `name` in the caller's scope to a real bool from the value of xacro arg `arg`;
       anything but true/false/1/0 is an error. -->
  <xacro:macro name="gurdy_bool" params="name arg value">
    <xacro:unless value="${value in (True, False, 'true', 'false', 'True', 'False', '1', '0')}">
      ${xacro.fatal('arg ' + arg + ' must be true or false, not "' + str(value) + '"')}
    </xacro:unless>
    <xacro:if value="${value}">
      <xacro:property name="${name}" value="${True}" scope="parent"/>
    </xacro:if>
    <xacro:unless value="${value}">
      <xacro:property name="${name}" value="${False}" scope="parent"/>
    </xacro:unless>
  </xacro:macro>

  <!-- <origin> from two 3-lists -->
  <xacro:macro name="gurdy_origin" params="xyz rpy:=${[0, 0, 0]}">
    <origin xyz="${' '.join(map(str, xyz))}" rpy="${' '.join(map(str, rpy))}"/>
  </xacro:macro>

  <!-- <geometry> from a geometry.yaml entry -->
  <xacro:macro name="gurdy_geometry" params="shape">
    <xacro:unless value="${shape.shape in ('box', 'cylinder', 'sphere')}">
      ${xacro.fatal('unknown shape in geometry.yaml: ' + str(shape.shape))}
    </xacro:unless>
    <geometry>
      <xacro:if value="${shape.shape == 'box'}">
        <box size="${' '.join(map(str, shape.size))}"/>
      </xacro:if>
      <xacro:if value="${shape.shape == 'cylinder'}">
        <cylinder radius="${shape.radius}" length="${shape.length}"/>
      </xacro:if>
      <xacro:if value="${shape.shape == 'sphere'}">
        <sphere radius="${shape.radius}"/>
      </xacro:if>
    </geometry>
  </xacro:macro>

  <!-- <inertial> of a solid shape (about its centre, axes of the link frame), times `scale` -->
  <xacro:macro name="gurdy_inertial" params="shape mass scale">
    <xacro:if value="${shape.shape == 'cylinder'}">
      <xacro:property name="i_xy" value="${scale * mass * (3 * shape.radius**2 + shape.length**2) / 12}"/>
      <xacro:property name="i_d" value="${[i_xy, i_xy, scale * mass * shape.radius**2 / 2]}"/>
    </xacro:if>
    <xacro:if value="${shape.shape == 'sphere'}">
      <xacro:property name="i_s" value="${scale * 2 * mass * shape.radius**2 / 5}"/>
      <xacro:property name="i_d" value="${[i_s, i_s, i_s]}"/>
    </xacro:if>
    <xacro:if value="${shape.shape == 'box'}">
      <xacro:property name="s" value="${shape.size}"/>
      <xacro:property name="i_d" value="${[scale * mass * (s[1]**2 + s[2]**2) / 12,
                                           scale * mass * (s[0]**2 + s[2]**2) / 12,
                                           scale * mass * (s[0]**2 + s[1]**2) / 12]}"/>
    </xacro:if>
    <!-- 10 significant digits: drops float noise such as 1.2500000000000002e-05 -->
    <xacro:property name="i" value="${[float('%.10g' % v) for v in i_d]}"/>
    <inertial>
      <xacro:gurdy_origin xyz="${shape.origin}"/>
      <mass value="${mass}"/>
      <inertia ixx="${i[0]}" ixy="0" ixz="0" iyy="${i[1]}" iyz="0" izz="${i[2]}"/>
    </inertial>
  </xacro:macro>

  <!-- A link of kind `role` (a key of geometry.yaml): visual (mesh or shape), collision (shape),
       inertial (when inertial.yaml gives it a mass); `extra_visual` (a geometry.yaml key, or None)
       adds a second, visual-only shape in the link's colour. -->
  <xacro:macro name="gurdy_link" params="name role meshes extra_visual:=${None}">
    <xacro:property name="shape" value="${gurdy_geometry[role]}"/>
    <xacro:property name="use_mesh" value="${meshes and role in gurdy_visual.mesh}"/>
    <link name="${name}">
      <visual>
        <xacro:if value="${use_mesh}">
          <xacro:gurdy_origin xyz="${[0, 0, 0]}"/>
          <geometry>
            <mesh filename="${gurdy_visual.mesh_dir}/${gurdy_visual.mesh[role]}"/>
          </geometry>
        </xacro:if>
        <xacro:unless value="${use_mesh}">
          <xacro:gurdy_origin xyz="${shape.origin}"/>
          <xacro:gurdy_geometry shape="${shape}"/>
        </xacro:unless>
        <material name="${gurdy_visual.material[role].name}"/>
      </visual>
      <xacro:if value="${extra_visual is not None}">
        <xacro:property name="extra" value="${gurdy_geometry[extra_visual]}"/>
        <visual>
          <xacro:gurdy_origin xyz="${extra.origin}"/>
          <xacro:gurdy_geometry shape="${extra}"/>
          <material name="${gurdy_visual.material[role].name}"/>
        </visual>
      </xacro:if>
      <collision>
        <xacro:gurdy_origin xyz="${shape.origin}"/>
        <xacro:gurdy_geometry shape="${shape}"/>
      </collision>
      <xacro:if value="${role in gurdy_inertial.mass}">
        <xacro:gurdy_inertial shape="${shape}" mass="${gurdy_inertial.mass[role]}"
                              scale="${gurdy_inertial.inertia_scale[role]}"/>
      </xacro:if>
    </link>
  </xacro:macro>

  <!-- A joint; `placement` is a joints.yaml entry (xyz, rpy), `axis` a 3-list (not for fixed
       joints), `limit` a limits entry or None -->
  <xacro:macro name="gurdy_joint"
               params="name type parent child placement axis:=${gurdy_joints.axis} limit:=${None}">
    <joint name="${name}" type="${type}">
      <parent link="${parent}"/>
      <child link="${child}"/>
      <xacro:gurdy_origin xyz="${placement.xyz}" rpy="${placement.rpy}"/>
      <xacro:unless value="${type == 'fixed'}">
        <axis xyz="${' '.join(map(str, axis))}"/>
      </xacro:unless>
      <xacro:if value="${limit is not None}">
        <limit lower="${limit.lower}" upper="${limit.upper}" effort="${limit.effort}"
               velocity="${limit.velocity}"/>
      </xacro:if>
    </joint>
  </xacro:macro>
</robot>
