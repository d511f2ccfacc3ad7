<?xml version="1.0" encoding="UTF-8"?>
<!-- The one model description of FlexibleLinkPiezo. build.rs generates the FMI layer's
     value-reference table from it and checks the guid, a hash of this file with the guid blanked. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="FlexibleLinkPiezo"
  guid="{dcb4fe61-b3e0-32b7-fe69-4d586d5c0705}"
  description="Finite-element model of a horizontal flexible link on a servo motor, with a piezoelectric actuator near the root and a strain gauge (IMECS 2014 paper, Table I). Input the motor's angular acceleration and the actuator voltage; output the gauge strain."
  version="0.1.0"
  generationTool="FlexibleLinkPiezo (hand-written description)"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <ModelExchange
    modelIdentifier="FlexibleLinkPiezo"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>
  <CoSimulation
    modelIdentifier="FlexibleLinkPiezo"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="V"><BaseUnit kg="1" m="2" s="-3" A="-1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m2"><BaseUnit m="2"/></Unit>
    <Unit name="m4"><BaseUnit m="4"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.m/V"><BaseUnit s="1" A="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="1"><BaseUnit/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes, parameter changes and other notable events"/>
    <Category name="logCalls" description="Every FMI function call and its arguments; off until fmi2SetDebugLogging names it, names logAll or passes no categories (loggingOn alone does not enable it)"/>
    <Category name="logStatusWarning" description="Messages of calls that return fmi2Warning"/>
    <Category name="logStatusError" description="Messages of calls that return fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Messages of calls that return fmi2Fatal (always logged)"/>
    <Category name="logAll" description="All of the categories above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="5" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="motor_acceleration" valueReference="0" description="Motor angular acceleration (the prescribed hub motion); ignored in torque mode (hub_drive = 2), where drive_torque drives the hub" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="actuator_voltage" valueReference="1" description="Voltage requested of the piezo driver, before the driver's saturation to [voltage_min, voltage_max]" causality="input" variability="continuous">
      <Real unit="V" start="0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="strain" valueReference="10" description="Surface strain at the strain gauge (gauge_position from the motor axis)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="tip_deflection" valueReference="11" description="Lateral deflection of the link's free end in the rotating frame" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="motor_angle" valueReference="12" description="Motor angle, integrated from motor_acceleration (in torque mode, from the coupled hub and beam equations)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="motor_speed" valueReference="13" description="Motor angular speed, integrated from motor_acceleration (in torque mode, from the coupled hub and beam equations)" causality="output" variability="continuous">
      <Real unit="rad/s" derivative="5"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="actuator_moment" valueReference="14" description="Bending moment the actuator applies: piezo_constant times the saturated voltage (0 in Model I)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="natural_frequency[1]" valueReference="20" description="Natural frequency of mode 1 at the initial motor speed, with the chosen stiffening setting (0: a mode the rotation made divergent)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="natural_frequency[2]" valueReference="21" description="Natural frequency of mode 2 at the initial motor speed, with the chosen stiffening setting (0: a mode the rotation made divergent)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="natural_frequency[3]" valueReference="22" description="Natural frequency of mode 3 at the initial motor speed, with the chosen stiffening setting (0: a mode the rotation made divergent)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="natural_frequency[4]" valueReference="23" description="Natural frequency of mode 4 at the initial motor speed, with the chosen stiffening setting (0: a mode the rotation made divergent)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="natural_frequency[5]" valueReference="24" description="Natural frequency of mode 5 at the initial motor speed, with the chosen stiffening setting (0: a mode the rotation made divergent)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="model" valueReference="200" description="Model preset: 1 = Model I (clamp and bare link, no actuator), 2 = Model II (with the piezo actuator)" causality="parameter" variability="fixed">
      <Integer start="2" min="1" max="2"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="mesh_refinement" valueReference="201" description="Each element of the preset's mesh is split into this many equal elements" causality="parameter" variability="fixed">
      <Integer start="1" min="1" max="20"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="geometric_stiffening" valueReference="300" description="Add the centrifugal (geometric) stiffening that the paper's model leaves out" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="link_length" valueReference="100" description="Length of the aluminium link" causality="parameter" variability="fixed">
      <Real unit="m" start="0.35"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="link_youngs_modulus" valueReference="101" description="Young's modulus of the aluminium link" causality="parameter" variability="fixed">
      <Real unit="Pa" start="70.3e9"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="link_area" valueReference="102" description="Cross-section area of the aluminium link" causality="parameter" variability="fixed">
      <Real unit="m2" start="1.95e-5"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="link_area_moment" valueReference="103" description="Area moment of the section of the aluminium link about its bending axis" causality="parameter" variability="fixed">
      <Real unit="m4" start="2.75e-12"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="link_density" valueReference="104" description="Density of the aluminium link" causality="parameter" variability="fixed">
      <Real unit="kg/m3" start="2680"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="clamp_length" valueReference="110" description="Length of the rigid clamp part on the motor shaft" causality="parameter" variability="fixed">
      <Real unit="m" start="0.041"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="clamp_youngs_modulus" valueReference="111" description="Young's modulus of the rigid clamp part on the motor shaft" causality="parameter" variability="fixed">
      <Real unit="Pa" start="7.0e13"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="clamp_area" valueReference="112" description="Cross-section area of the rigid clamp part on the motor shaft" causality="parameter" variability="fixed">
      <Real unit="m2" start="8.09e-4"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="clamp_area_moment" valueReference="113" description="Area moment of the section of the rigid clamp part on the motor shaft about its bending axis" causality="parameter" variability="fixed">
      <Real unit="m4" start="3.06e-8"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="clamp_density" valueReference="114" description="Density of the rigid clamp part on the motor shaft" causality="parameter" variability="fixed">
      <Real unit="kg/m3" start="950"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="actuator_length" valueReference="120" description="Length of the multilayer piezo actuator" causality="parameter" variability="fixed">
      <Real unit="m" start="0.02"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="actuator_youngs_modulus" valueReference="121" description="Young's modulus of the multilayer piezo actuator" causality="parameter" variability="fixed">
      <Real unit="Pa" start="44.0e9"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="actuator_area" valueReference="122" description="Cross-section area of the multilayer piezo actuator" causality="parameter" variability="fixed">
      <Real unit="m2" start="1.58e-5"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="actuator_area_moment" valueReference="123" description="Area moment of the section of the multilayer piezo actuator about its bending axis" causality="parameter" variability="fixed">
      <Real unit="m4" start="1.61e-11"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="actuator_density" valueReference="124" description="Density of the multilayer piezo actuator" causality="parameter" variability="fixed">
      <Real unit="kg/m3" start="3330"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="stiffness_damping" valueReference="130" description="Stiffness-proportional damping alpha (C = alpha K + beta M)" causality="parameter" variability="fixed">
      <Real unit="s" start="2.5e-4"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="mass_damping" valueReference="131" description="Mass-proportional damping beta (C = alpha K + beta M)" causality="parameter" variability="fixed">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="gauge_position" valueReference="132" description="Strain gauge position, measured from the motor axis" causality="parameter" variability="fixed">
      <Real unit="m" start="0.111"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="initial_angle" valueReference="133" description="Initial motor angle" causality="parameter" variability="fixed">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="initial_speed" valueReference="134" description="Initial motor speed (also the speed at which natural_frequency is computed)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="piezo_constant" valueReference="140" description="Piezo constant d1: the actuator's moment per volt" causality="parameter" variability="tunable">
      <Real unit="N.m/V" start="1e-3"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="link_thickness" valueReference="141" description="Link thickness h: the gauge reads -(h/2) times the curvature (default sqrt(12 link_area_moment / link_area))" causality="parameter" variability="tunable">
      <Real unit="m" start="0.0013008872711759818"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="voltage_min" valueReference="142" description="Lower limit of the driver's output voltage (0 for a one-sided driver)" causality="parameter" variability="tunable">
      <Real unit="V" start="-150"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="voltage_max" valueReference="143" description="Upper limit of the driver's output voltage" causality="parameter" variability="tunable">
      <Real unit="V" start="150"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="gauge_element" valueReference="202" description="Which element the gauge reads when gauge_position is on a node, where the FE curvature jumps: 1 = the outboard element, 2 = the inboard element (at the actuator's outer node, 0.061 m in Model II, a sensor collocated with the actuator), 3 = the mean of the two. Off the nodes all three read the same" causality="parameter" variability="fixed">
      <Integer start="1" min="1" max="3"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="actuator_stiffness" valueReference="301" description="Model II: the actuator element's bending stiffness is the link's plus the patch's own EI (false: the link's alone; the patch's mass is added either way)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="hub_torque" valueReference="15" description="Torque about the motor axis that the shaft applies to the clamp part, the link and the actuator to impose motor_acceleration, every rotating-frame term of the model kept (docs/MODEL.md, section Hub torque). It depends directly on motor_acceleration (a jump of it meets the inertia link_inertia minus the elastic part's share) and on actuator_voltage: read after fmi2SetReal it uses the values just set; after fmi2DoStep, those of the step just taken at its end (extrapolated with their derivatives)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="motor_torque" valueReference="16" description="Torque the motor must produce: hub_torque plus hub_inertia times motor_acceleration (same time and inputs as hub_torque)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="hub_inertia" valueReference="150" description="Inertia of the motor's rotor and hub about the motor axis (enters motor_torque only)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="link_inertia" valueReference="151" description="Rigid inertia of the clamp part, the link and the actuator about the motor axis, the integral of rho S x^2 over the beam (the torque of a rigid link is link_inertia times motor_acceleration)" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="drive_torque" valueReference="2" description="Torque the motor applies to the hub in torque mode (hub_drive = 2), before the bearing's friction; ignored when motor_acceleration is prescribed" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="hub_acceleration" valueReference="17" description="Angular acceleration of the hub: motor_acceleration when it is prescribed; in torque mode that of the coupled hub and beam equations, which depends directly on drive_torque and actuator_voltage (read as hub_torque is)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="hub_friction" valueReference="152" description="Viscous friction of the hub's bearing in torque mode: a torque of -hub_friction times motor_speed" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="hub_drive" valueReference="203" description="What drives the hub: 1 = the prescribed motor_acceleration; 2 = torque mode, drive_torque on a hub of inertia hub_inertia with friction hub_friction, motor_angle, motor_speed and hub_acceleration following from the coupled hub and beam equations" causality="parameter" variability="fixed">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="me_modes" valueReference="210" description="Model Exchange: how many of the resting beam's lowest modes are continuous states (the modal_displacement and modal_velocity slots 1..me_modes; the others stay 0 with zero derivative), at most the mesh's mode count: 44, all modes, on the default Model II mesh, 12 on Model I; a count beyond the mesh's is refused at fmi2ExitInitializationMode. Co-Simulation integrates every mode and ignores it" causality="parameter" variability="fixed">
      <Integer min="1" max="44" start="10"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="me_static_correction" valueReference="302" description="Model Exchange: add to strain and tip_deflection the quasi-static response of the modes past me_modes to motor_acceleration and the saturated actuator_voltage (the residual flexibility of the resting beam; the mode-acceleration method), which makes both outputs depend directly on those inputs. Co-Simulation integrates every mode and ignores it" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="der(motor_speed)" valueReference="1000" description="Motor angular acceleration as the state equations see it: motor_acceleration (Model Exchange state derivative)" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="6"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="modal_displacement[1]" valueReference="1001" description="Modal coordinate of mode 1 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="modal_displacement[2]" valueReference="1002" description="Modal coordinate of mode 2 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="modal_displacement[3]" valueReference="1003" description="Modal coordinate of mode 3 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="modal_displacement[4]" valueReference="1004" description="Modal coordinate of mode 4 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="modal_displacement[5]" valueReference="1005" description="Modal coordinate of mode 5 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="modal_displacement[6]" valueReference="1006" description="Modal coordinate of mode 6 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="modal_displacement[7]" valueReference="1007" description="Modal coordinate of mode 7 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="modal_displacement[8]" valueReference="1008" description="Modal coordinate of mode 8 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="modal_displacement[9]" valueReference="1009" description="Modal coordinate of mode 9 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="modal_displacement[10]" valueReference="1010" description="Modal coordinate of mode 10 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="modal_displacement[11]" valueReference="1011" description="Modal coordinate of mode 11 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="modal_displacement[12]" valueReference="1012" description="Modal coordinate of mode 12 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="modal_displacement[13]" valueReference="1013" description="Modal coordinate of mode 13 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="modal_displacement[14]" valueReference="1014" description="Modal coordinate of mode 14 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="modal_displacement[15]" valueReference="1015" description="Modal coordinate of mode 15 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="modal_displacement[16]" valueReference="1016" description="Modal coordinate of mode 16 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="modal_displacement[17]" valueReference="1017" description="Modal coordinate of mode 17 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="modal_displacement[18]" valueReference="1018" description="Modal coordinate of mode 18 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="modal_displacement[19]" valueReference="1019" description="Modal coordinate of mode 19 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="modal_displacement[20]" valueReference="1020" description="Modal coordinate of mode 20 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="modal_displacement[21]" valueReference="1021" description="Modal coordinate of mode 21 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="modal_displacement[22]" valueReference="1022" description="Modal coordinate of mode 22 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="modal_displacement[23]" valueReference="1023" description="Modal coordinate of mode 23 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="modal_displacement[24]" valueReference="1024" description="Modal coordinate of mode 24 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="modal_displacement[25]" valueReference="1025" description="Modal coordinate of mode 25 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="modal_displacement[26]" valueReference="1026" description="Modal coordinate of mode 26 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="modal_displacement[27]" valueReference="1027" description="Modal coordinate of mode 27 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="modal_displacement[28]" valueReference="1028" description="Modal coordinate of mode 28 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="modal_displacement[29]" valueReference="1029" description="Modal coordinate of mode 29 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="modal_displacement[30]" valueReference="1030" description="Modal coordinate of mode 30 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="modal_displacement[31]" valueReference="1031" description="Modal coordinate of mode 31 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="modal_displacement[32]" valueReference="1032" description="Modal coordinate of mode 32 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="modal_displacement[33]" valueReference="1033" description="Modal coordinate of mode 33 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="modal_displacement[34]" valueReference="1034" description="Modal coordinate of mode 34 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="modal_displacement[35]" valueReference="1035" description="Modal coordinate of mode 35 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="modal_displacement[36]" valueReference="1036" description="Modal coordinate of mode 36 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="modal_displacement[37]" valueReference="1037" description="Modal coordinate of mode 37 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="modal_displacement[38]" valueReference="1038" description="Modal coordinate of mode 38 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="modal_displacement[39]" valueReference="1039" description="Modal coordinate of mode 39 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="modal_displacement[40]" valueReference="1040" description="Modal coordinate of mode 40 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="modal_displacement[41]" valueReference="1041" description="Modal coordinate of mode 41 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="modal_displacement[42]" valueReference="1042" description="Modal coordinate of mode 42 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="modal_displacement[43]" valueReference="1043" description="Modal coordinate of mode 43 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="modal_displacement[44]" valueReference="1044" description="Modal coordinate of mode 44 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="modal_velocity[1]" valueReference="1101" description="Rate of modal_displacement[1] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="53"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="modal_velocity[2]" valueReference="1102" description="Rate of modal_displacement[2] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="54"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="modal_velocity[3]" valueReference="1103" description="Rate of modal_displacement[3] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="55"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="modal_velocity[4]" valueReference="1104" description="Rate of modal_displacement[4] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="56"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="modal_velocity[5]" valueReference="1105" description="Rate of modal_displacement[5] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="57"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="modal_velocity[6]" valueReference="1106" description="Rate of modal_displacement[6] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="58"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="modal_velocity[7]" valueReference="1107" description="Rate of modal_displacement[7] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="59"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="modal_velocity[8]" valueReference="1108" description="Rate of modal_displacement[8] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="60"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="modal_velocity[9]" valueReference="1109" description="Rate of modal_displacement[9] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="61"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="modal_velocity[10]" valueReference="1110" description="Rate of modal_displacement[10] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="62"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="modal_velocity[11]" valueReference="1111" description="Rate of modal_displacement[11] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="63"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="modal_velocity[12]" valueReference="1112" description="Rate of modal_displacement[12] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="64"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="modal_velocity[13]" valueReference="1113" description="Rate of modal_displacement[13] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="65"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="modal_velocity[14]" valueReference="1114" description="Rate of modal_displacement[14] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="66"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="modal_velocity[15]" valueReference="1115" description="Rate of modal_displacement[15] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="67"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="modal_velocity[16]" valueReference="1116" description="Rate of modal_displacement[16] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="68"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="modal_velocity[17]" valueReference="1117" description="Rate of modal_displacement[17] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="69"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="modal_velocity[18]" valueReference="1118" description="Rate of modal_displacement[18] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="70"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="modal_velocity[19]" valueReference="1119" description="Rate of modal_displacement[19] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="71"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="modal_velocity[20]" valueReference="1120" description="Rate of modal_displacement[20] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="72"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="modal_velocity[21]" valueReference="1121" description="Rate of modal_displacement[21] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="73"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="modal_velocity[22]" valueReference="1122" description="Rate of modal_displacement[22] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="74"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="modal_velocity[23]" valueReference="1123" description="Rate of modal_displacement[23] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="75"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="modal_velocity[24]" valueReference="1124" description="Rate of modal_displacement[24] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="76"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="modal_velocity[25]" valueReference="1125" description="Rate of modal_displacement[25] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="77"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="modal_velocity[26]" valueReference="1126" description="Rate of modal_displacement[26] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="78"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="modal_velocity[27]" valueReference="1127" description="Rate of modal_displacement[27] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="79"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="modal_velocity[28]" valueReference="1128" description="Rate of modal_displacement[28] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="80"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="modal_velocity[29]" valueReference="1129" description="Rate of modal_displacement[29] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="81"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="modal_velocity[30]" valueReference="1130" description="Rate of modal_displacement[30] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="82"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="modal_velocity[31]" valueReference="1131" description="Rate of modal_displacement[31] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="83"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="modal_velocity[32]" valueReference="1132" description="Rate of modal_displacement[32] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="84"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="modal_velocity[33]" valueReference="1133" description="Rate of modal_displacement[33] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="85"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="modal_velocity[34]" valueReference="1134" description="Rate of modal_displacement[34] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="86"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="modal_velocity[35]" valueReference="1135" description="Rate of modal_displacement[35] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="87"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="modal_velocity[36]" valueReference="1136" description="Rate of modal_displacement[36] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="88"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="modal_velocity[37]" valueReference="1137" description="Rate of modal_displacement[37] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="89"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="modal_velocity[38]" valueReference="1138" description="Rate of modal_displacement[38] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="90"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="modal_velocity[39]" valueReference="1139" description="Rate of modal_displacement[39] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="91"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="modal_velocity[40]" valueReference="1140" description="Rate of modal_displacement[40] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="92"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="modal_velocity[41]" valueReference="1141" description="Rate of modal_displacement[41] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="93"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="modal_velocity[42]" valueReference="1142" description="Rate of modal_displacement[42] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="94"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="modal_velocity[43]" valueReference="1143" description="Rate of modal_displacement[43] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="95"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="modal_velocity[44]" valueReference="1144" description="Rate of modal_displacement[44] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="96"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="der(modal_velocity[1])" valueReference="1201" description="Modal acceleration of mode 1: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="97"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="der(modal_velocity[2])" valueReference="1202" description="Modal acceleration of mode 2: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="98"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="der(modal_velocity[3])" valueReference="1203" description="Modal acceleration of mode 3: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="99"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="der(modal_velocity[4])" valueReference="1204" description="Modal acceleration of mode 4: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="100"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="der(modal_velocity[5])" valueReference="1205" description="Modal acceleration of mode 5: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="101"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="der(modal_velocity[6])" valueReference="1206" description="Modal acceleration of mode 6: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="102"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="der(modal_velocity[7])" valueReference="1207" description="Modal acceleration of mode 7: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="103"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="der(modal_velocity[8])" valueReference="1208" description="Modal acceleration of mode 8: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="104"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="der(modal_velocity[9])" valueReference="1209" description="Modal acceleration of mode 9: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="105"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="der(modal_velocity[10])" valueReference="1210" description="Modal acceleration of mode 10: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="106"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="der(modal_velocity[11])" valueReference="1211" description="Modal acceleration of mode 11: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="107"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="der(modal_velocity[12])" valueReference="1212" description="Modal acceleration of mode 12: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="108"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="der(modal_velocity[13])" valueReference="1213" description="Modal acceleration of mode 13: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="109"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="der(modal_velocity[14])" valueReference="1214" description="Modal acceleration of mode 14: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="110"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="der(modal_velocity[15])" valueReference="1215" description="Modal acceleration of mode 15: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="111"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="der(modal_velocity[16])" valueReference="1216" description="Modal acceleration of mode 16: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="112"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="der(modal_velocity[17])" valueReference="1217" description="Modal acceleration of mode 17: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="113"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="der(modal_velocity[18])" valueReference="1218" description="Modal acceleration of mode 18: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="114"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="der(modal_velocity[19])" valueReference="1219" description="Modal acceleration of mode 19: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="115"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="der(modal_velocity[20])" valueReference="1220" description="Modal acceleration of mode 20: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="116"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="der(modal_velocity[21])" valueReference="1221" description="Modal acceleration of mode 21: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="117"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="der(modal_velocity[22])" valueReference="1222" description="Modal acceleration of mode 22: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="118"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="der(modal_velocity[23])" valueReference="1223" description="Modal acceleration of mode 23: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="119"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="der(modal_velocity[24])" valueReference="1224" description="Modal acceleration of mode 24: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="120"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="der(modal_velocity[25])" valueReference="1225" description="Modal acceleration of mode 25: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="121"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="der(modal_velocity[26])" valueReference="1226" description="Modal acceleration of mode 26: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="122"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="der(modal_velocity[27])" valueReference="1227" description="Modal acceleration of mode 27: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="123"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="der(modal_velocity[28])" valueReference="1228" description="Modal acceleration of mode 28: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="124"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="der(modal_velocity[29])" valueReference="1229" description="Modal acceleration of mode 29: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="125"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="der(modal_velocity[30])" valueReference="1230" description="Modal acceleration of mode 30: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="126"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="der(modal_velocity[31])" valueReference="1231" description="Modal acceleration of mode 31: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="127"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="der(modal_velocity[32])" valueReference="1232" description="Modal acceleration of mode 32: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="128"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="der(modal_velocity[33])" valueReference="1233" description="Modal acceleration of mode 33: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="129"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="der(modal_velocity[34])" valueReference="1234" description="Modal acceleration of mode 34: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="130"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="der(modal_velocity[35])" valueReference="1235" description="Modal acceleration of mode 35: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="131"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="der(modal_velocity[36])" valueReference="1236" description="Modal acceleration of mode 36: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="132"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="der(modal_velocity[37])" valueReference="1237" description="Modal acceleration of mode 37: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="133"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="der(modal_velocity[38])" valueReference="1238" description="Modal acceleration of mode 38: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="134"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="der(modal_velocity[39])" valueReference="1239" description="Modal acceleration of mode 39: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="135"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="der(modal_velocity[40])" valueReference="1240" description="Modal acceleration of mode 40: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="136"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="der(modal_velocity[41])" valueReference="1241" description="Modal acceleration of mode 41: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="137"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="der(modal_velocity[42])" valueReference="1242" description="Modal acceleration of mode 42: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="138"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="der(modal_velocity[43])" valueReference="1243" description="Modal acceleration of mode 43: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="139"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="der(modal_velocity[44])" valueReference="1244" description="Modal acceleration of mode 44: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="140"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies="1 2 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="4" dependencies="1 2 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="5" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="6" dependencies="6" dependenciesKind="dependent"/>
      <Unknown index="7" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="42" dependencies="1 2 6 46 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="1 2 6 46 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 2 6 46 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="6" dependencies="6" dependenciesKind="dependent"/>
      <Unknown index="52" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="97" dependencies="97" dependenciesKind="dependent"/>
      <Unknown index="98" dependencies="98" dependenciesKind="dependent"/>
      <Unknown index="99" dependencies="99" dependenciesKind="dependent"/>
      <Unknown index="100" dependencies="100" dependenciesKind="dependent"/>
      <Unknown index="101" dependencies="101" dependenciesKind="dependent"/>
      <Unknown index="102" dependencies="102" dependenciesKind="dependent"/>
      <Unknown index="103" dependencies="103" dependenciesKind="dependent"/>
      <Unknown index="104" dependencies="104" dependenciesKind="dependent"/>
      <Unknown index="105" dependencies="105" dependenciesKind="dependent"/>
      <Unknown index="106" dependencies="106" dependenciesKind="dependent"/>
      <Unknown index="107" dependencies="107" dependenciesKind="dependent"/>
      <Unknown index="108" dependencies="108" dependenciesKind="dependent"/>
      <Unknown index="109" dependencies="109" dependenciesKind="dependent"/>
      <Unknown index="110" dependencies="110" dependenciesKind="dependent"/>
      <Unknown index="111" dependencies="111" dependenciesKind="dependent"/>
      <Unknown index="112" dependencies="112" dependenciesKind="dependent"/>
      <Unknown index="113" dependencies="113" dependenciesKind="dependent"/>
      <Unknown index="114" dependencies="114" dependenciesKind="dependent"/>
      <Unknown index="115" dependencies="115" dependenciesKind="dependent"/>
      <Unknown index="116" dependencies="116" dependenciesKind="dependent"/>
      <Unknown index="117" dependencies="117" dependenciesKind="dependent"/>
      <Unknown index="118" dependencies="118" dependenciesKind="dependent"/>
      <Unknown index="119" dependencies="119" dependenciesKind="dependent"/>
      <Unknown index="120" dependencies="120" dependenciesKind="dependent"/>
      <Unknown index="121" dependencies="121" dependenciesKind="dependent"/>
      <Unknown index="122" dependencies="122" dependenciesKind="dependent"/>
      <Unknown index="123" dependencies="123" dependenciesKind="dependent"/>
      <Unknown index="124" dependencies="124" dependenciesKind="dependent"/>
      <Unknown index="125" dependencies="125" dependenciesKind="dependent"/>
      <Unknown index="126" dependencies="126" dependenciesKind="dependent"/>
      <Unknown index="127" dependencies="127" dependenciesKind="dependent"/>
      <Unknown index="128" dependencies="128" dependenciesKind="dependent"/>
      <Unknown index="129" dependencies="129" dependenciesKind="dependent"/>
      <Unknown index="130" dependencies="130" dependenciesKind="dependent"/>
      <Unknown index="131" dependencies="131" dependenciesKind="dependent"/>
      <Unknown index="132" dependencies="132" dependenciesKind="dependent"/>
      <Unknown index="133" dependencies="133" dependenciesKind="dependent"/>
      <Unknown index="134" dependencies="134" dependenciesKind="dependent"/>
      <Unknown index="135" dependencies="135" dependenciesKind="dependent"/>
      <Unknown index="136" dependencies="136" dependenciesKind="dependent"/>
      <Unknown index="137" dependencies="137" dependenciesKind="dependent"/>
      <Unknown index="138" dependencies="138" dependenciesKind="dependent"/>
      <Unknown index="139" dependencies="139" dependenciesKind="dependent"/>
      <Unknown index="140" dependencies="140" dependenciesKind="dependent"/>
      <Unknown index="141" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="142" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="143" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="144" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 100" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="145" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 101" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="146" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 102" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="147" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 103" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="148" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="149" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 105" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="150" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 106" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="151" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="152" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 108" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="153" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 109" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="154" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 110" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="155" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 111" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="156" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 112" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="157" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 113" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="158" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 114" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="159" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="160" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 116" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="161" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 117" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="162" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="163" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 119" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="164" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 120" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="165" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 121" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="166" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="167" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="168" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 124" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="169" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="170" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="171" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 127" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="172" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 128" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="173" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="174" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="175" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 131" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="176" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 132" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="177" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 133" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="178" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 134" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="179" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 135" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="180" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 136" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="181" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 137" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="182" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 138" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="183" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 139" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="184" dependencies="1 2 6 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="3" dependencies="1 2 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 33 36 37 38 39 40 41 50 51"/>
      <Unknown index="4" dependencies="1 2 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 36 38 39 41 50 51"/>
      <Unknown index="5" dependencies="34"/>
      <Unknown index="6" dependencies="35"/>
      <Unknown index="7" dependencies="2 13 36 38 39"/>
      <Unknown index="8" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 35 41"/>
      <Unknown index="9" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 35 41"/>
      <Unknown index="10" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 35 41"/>
      <Unknown index="11" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 35 41"/>
      <Unknown index="12" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 35 41"/>
      <Unknown index="42" dependencies="1 2 13 14 16 18 20 21 23 25 26 28 30 35 36 38 39 44 46 48 49"/>
      <Unknown index="43" dependencies="1 2 13 14 16 18 20 21 23 25 26 28 30 35 36 38 39 44 46 48 49"/>
      <Unknown index="45" dependencies="13 16 18 20 21 23 25 26 28 30"/>
      <Unknown index="47" dependencies="1 2 13 14 16 18 20 21 23 25 26 28 30 35 36 38 39 44 46 48 49"/>
      <Unknown index="52" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
