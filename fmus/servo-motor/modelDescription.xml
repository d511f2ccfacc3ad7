<?xml version="1.0" encoding="UTF-8"?>
<!-- The one model description of ServoMotor. build.rs generates the value-reference table from
     it and checks the guid, a hash of this file with the guid blanked. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="ServoMotor"
  guid="{3cb46a78-18c7-a176-bf7f-9dc3c60f6b65}"
  description="Rigid-body position servo of the motor: motor_torque = J reference_acceleration + Kp (reference_angle - motor_angle) + Kd (reference_speed - motor_speed), clamped to [-torque_limit, torque_limit], with Kp = J wb^2 and Kd = 2 zeta J wb (wb = 2 pi bandwidth), sampled every sample_period and held between samples. A communication step must be a whole multiple of sample_period (it runs that many samples, the inputs held); any other step is refused with fmi2Error."
  version="0.1.0"
  generationTool="FlexibleLinkPiezo (hand-written description)"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="ServoMotor"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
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
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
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
    <ScalarVariable name="reference_angle" valueReference="0" description="Reference motor angle theta_r, sampled at each sample instant" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="reference_speed" valueReference="1" description="Reference motor speed, the derivative of reference_angle" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="reference_acceleration" valueReference="2" description="Reference motor acceleration for the inertia feedforward; best the reference's mean over the step (the MotionProfile FMU's motor_acceleration)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="motor_angle" valueReference="3" description="Measured motor angle theta" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="motor_speed" valueReference="4" description="Measured motor speed" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="motor_torque" valueReference="5" description="Torque for the motor, held between samples, within [-torque_limit, torque_limit]; the current inputs feed through at once" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="inertia" valueReference="6" description="Rigid inertia J about the motor axis: the hub's own plus the integral of rho S x^2 over the beam from the axis (1.0605e-3 for Table I's Model II beam alone); > 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1.0605e-3" min="0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="bandwidth" valueReference="7" description="Natural frequency wb/2pi of the rigid-body closed loop, well below the link's first mode; 2 pi bandwidth sample_period must stay below min(4 damping_ratio, (high_frequency_inertia/inertia)/damping_ratio), where the sampled loop turns unstable (high_frequency_inertia = 0 counts as inertia)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2" min="0"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="damping_ratio" valueReference="8" description="Damping ratio zeta of the rigid-body closed loop; > 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.7" min="0" max="1000"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="torque_limit" valueReference="9" description="Symmetric limit of motor_torque; > 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.5" min="0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="sample_period" valueReference="10" description="The servo's sample period; every communication step must be a whole multiple of it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001" min="0"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="proportional_gain" valueReference="11" description="Kp = inertia (2 pi bandwidth)^2" causality="calculatedParameter" variability="fixed">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="derivative_gain" valueReference="12" description="Kd = 2 damping_ratio inertia (2 pi bandwidth)" causality="calculatedParameter" variability="fixed">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="high_frequency_inertia" valueReference="13" description="Inertia J_N the motor's load presents to a torque alternating from sample to sample (the sampled loop's Nyquist frequency), between the load's instantaneous inertia and inertia; it bounds the bandwidth (see bandwidth). A hub carrying a flexible link presents far less than its rigid inertia: 2.88e-5 for Table I's link on a bare hub at sample_period = 0.001, which bounds a damping_ratio = 0.7 loop to 6.18 Hz (docs/MODEL.md, What a sampled servo drives). 0 (the default): the load is rigid at the sampling rate, J_N = inertia; at most inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0" min="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="6" dependencies="1 2 3 4 5" dependenciesKind="dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="6" dependencies="1 2 3 4 5 7 8 9 10"/>
      <Unknown index="12" dependencies="7 8"/>
      <Unknown index="13" dependencies="7 8 9"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
