<?xml version="1.0" encoding="UTF-8"?>
<!-- The one model description of MotionProfile. build.rs generates the value-reference table
     from it and checks the guid, a hash of this file with the guid blanked. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="MotionProfile"
  guid="{c552fb30-d85c-5530-228f-82d76827a45d}"
  description="Rest-to-rest motor-angle profile (cycloidal, bang-bang or trapezoidal velocity) of angle in duration from start_time. motor_acceleration at a communication point t is the mean of the profile's acceleration over [t, t + communication_step], so a plant that holds it over a step of that length reaches the profile's motor speed exactly. In Model Exchange motor_acceleration is the profile's acceleration at t, and the profile's corners are time events."
  version="0.1.0"
  generationTool="FlexibleLinkPiezo (hand-written description)"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <ModelExchange
    modelIdentifier="MotionProfile"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <CoSimulation
    modelIdentifier="MotionProfile"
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
    <Unit name="s"><BaseUnit s="1"/></Unit>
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
    <ScalarVariable name="motor_acceleration" valueReference="0" description="Co-Simulation: mean motor angular acceleration over [t, t + communication_step] from the communication point t; Model Exchange: the motor angular acceleration at t" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="motor_speed" valueReference="1" description="Motor angular speed at t" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="motor_angle" valueReference="2" description="Motor angle at t (0 before the move, angle after it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="profile" valueReference="3" description="Profile shape: 1 = cycloidal, 2 = bang-bang, 3 = trapezoidal velocity" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2" min="1" max="3"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="angle" valueReference="4" description="Angle turned by the move" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="1.5707963267948966"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="duration" valueReference="5" description="Duration of the move, greater than 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.3" min="0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="start_time" valueReference="6" description="Time the move starts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="acceleration_fraction" valueReference="7" description="Trapezoidal profile only: share of the duration spent accelerating (as much decelerating), in (0, 0.5]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.25" min="0" max="0.5"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="communication_step" valueReference="8" description="The step that follows each communication point, over which motor_acceleration is averaged: set it to the master's fixed step size" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001" min="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1" dependencies="4 5 6 7 8 9"/>
      <Unknown index="2" dependencies="4 5 6 7 8"/>
      <Unknown index="3" dependencies="4 5 6 7 8"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
