<?xml version="1.0" encoding="UTF-8"?>
<!-- The one model description of FlexibleLinkPiezo. build.rs generates the FMI layer's
     value-reference table from it and checks the guid, a hash of this file with the guid blanked. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="FlexibleLinkPiezo"
  guid="{519976d4-ab55-5c68-a089-b8f7cf7f6d7b}"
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
    <Category name="logCalls" description="Every FMI function call and its arguments"/>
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
    <ScalarVariable name="me_modes" valueReference="210" description="Model Exchange: how many of the resting beam's lowest modes are continuous states (the modal_displacement and modal_velocity slots 1..me_modes; the others stay 0 with zero derivative). Co-Simulation integrates every mode and ignores it" causality="parameter" variability="fixed">
      <Integer min="1" max="10" start="10"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="der(motor_speed)" valueReference="1000" description="Motor angular acceleration as the state equations see it: motor_acceleration (Model Exchange state derivative)" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="6"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="modal_displacement[1]" valueReference="1001" description="Modal coordinate of mode 1 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="modal_displacement[2]" valueReference="1002" description="Modal coordinate of mode 2 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="modal_displacement[3]" valueReference="1003" description="Modal coordinate of mode 3 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="modal_displacement[4]" valueReference="1004" description="Modal coordinate of mode 4 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="modal_displacement[5]" valueReference="1005" description="Modal coordinate of mode 5 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="modal_displacement[6]" valueReference="1006" description="Modal coordinate of mode 6 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="modal_displacement[7]" valueReference="1007" description="Modal coordinate of mode 7 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="modal_displacement[8]" valueReference="1008" description="Modal coordinate of mode 8 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="modal_displacement[9]" valueReference="1009" description="Modal coordinate of mode 9 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="modal_displacement[10]" valueReference="1010" description="Modal coordinate of mode 10 in the resting beam's mass-normalised modes (a Model Exchange state; 0 beyond me_modes in Model Exchange, and beyond the mesh's mode count)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="modal_velocity[1]" valueReference="1011" description="Rate of modal_displacement[1] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="52"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="modal_velocity[2]" valueReference="1012" description="Rate of modal_displacement[2] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="53"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="modal_velocity[3]" valueReference="1013" description="Rate of modal_displacement[3] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="54"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="modal_velocity[4]" valueReference="1014" description="Rate of modal_displacement[4] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="55"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="modal_velocity[5]" valueReference="1015" description="Rate of modal_displacement[5] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="56"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="modal_velocity[6]" valueReference="1016" description="Rate of modal_displacement[6] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="57"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="modal_velocity[7]" valueReference="1017" description="Rate of modal_displacement[7] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="58"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="modal_velocity[8]" valueReference="1018" description="Rate of modal_displacement[8] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="59"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="modal_velocity[9]" valueReference="1019" description="Rate of modal_displacement[9] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="60"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="modal_velocity[10]" valueReference="1020" description="Rate of modal_displacement[10] (a Model Exchange state)" causality="local" variability="continuous">
      <Real derivative="61"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="der(modal_velocity[1])" valueReference="1021" description="Modal acceleration of mode 1: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="62"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="der(modal_velocity[2])" valueReference="1022" description="Modal acceleration of mode 2: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="63"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="der(modal_velocity[3])" valueReference="1023" description="Modal acceleration of mode 3: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="64"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="der(modal_velocity[4])" valueReference="1024" description="Modal acceleration of mode 4: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="65"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="der(modal_velocity[5])" valueReference="1025" description="Modal acceleration of mode 5: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="66"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="der(modal_velocity[6])" valueReference="1026" description="Modal acceleration of mode 6: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="67"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="der(modal_velocity[7])" valueReference="1027" description="Modal acceleration of mode 7: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="68"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="der(modal_velocity[8])" valueReference="1028" description="Modal acceleration of mode 8: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="69"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="der(modal_velocity[9])" valueReference="1029" description="Modal acceleration of mode 9: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="70"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="der(modal_velocity[10])" valueReference="1030" description="Modal acceleration of mode 10: the modal equations' right-hand side at the current states and inputs" causality="local" variability="continuous">
      <Real derivative="71"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies="52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="4" dependencies="52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="5" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="6" dependencies="6" dependenciesKind="dependent"/>
      <Unknown index="7" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="42" dependencies="1 2 6 46 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="1 2 6 46 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 2 6 46 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="6" dependencies="6" dependenciesKind="dependent"/>
      <Unknown index="51" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="62" dependencies="62" dependenciesKind="dependent"/>
      <Unknown index="63" dependencies="63" dependenciesKind="dependent"/>
      <Unknown index="64" dependencies="64" dependenciesKind="dependent"/>
      <Unknown index="65" dependencies="65" dependenciesKind="dependent"/>
      <Unknown index="66" dependencies="66" dependenciesKind="dependent"/>
      <Unknown index="67" dependencies="67" dependenciesKind="dependent"/>
      <Unknown index="68" dependencies="68" dependenciesKind="dependent"/>
      <Unknown index="69" dependencies="69" dependenciesKind="dependent"/>
      <Unknown index="70" dependencies="70" dependenciesKind="dependent"/>
      <Unknown index="71" dependencies="71" dependenciesKind="dependent"/>
      <Unknown index="72" dependencies="1 2 6 52 53 54 55 56 57 58 59 60 61 62" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="1 2 6 52 53 54 55 56 57 58 59 60 61 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="74" dependencies="1 2 6 52 53 54 55 56 57 58 59 60 61 64" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="1 2 6 52 53 54 55 56 57 58 59 60 61 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="1 2 6 52 53 54 55 56 57 58 59 60 61 66" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="1 2 6 52 53 54 55 56 57 58 59 60 61 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="1 2 6 52 53 54 55 56 57 58 59 60 61 68" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="1 2 6 52 53 54 55 56 57 58 59 60 61 69" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="1 2 6 52 53 54 55 56 57 58 59 60 61 70" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="1 2 6 52 53 54 55 56 57 58 59 60 61 71" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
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
      <Unknown index="51" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="52" dependencies=""/>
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
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
