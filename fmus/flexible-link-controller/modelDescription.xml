<?xml version="1.0" encoding="UTF-8"?>
<!-- The one model description of FlexibleLinkController. build.rs generates the value-reference
     table from it and checks the guid, a hash of this file with the guid blanked. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="FlexibleLinkController"
  guid="{a88dcffb-9bae-ea87-236b-decf1632caa5}"
  description="Sampled-data vibration controller for the flexible link: reads the gauge strain and puts out the piezo actuator voltage by one of three laws (P, band-limited strain rate, positive position feedback), sampled every sample_period and clamped to [voltage_min, voltage_max]. A communication step must be a whole multiple of sample_period (it runs that many samples, the strain input held); any other step is refused with fmi2Error. In Model Exchange each sample is a time event, every sample_period from the start time."
  version="0.1.0"
  generationTool="FlexibleLinkPiezo (hand-written description)"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <ModelExchange
    modelIdentifier="FlexibleLinkController"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <CoSimulation
    modelIdentifier="FlexibleLinkController"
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
    <Unit name="V"><BaseUnit kg="1" m="2" s="-3" A="-1"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.m.s"><BaseUnit kg="1" m="2" s="-1"/></Unit>
    <Unit name="N.m/V"><BaseUnit s="1" A="1"/></Unit>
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
    <ScalarVariable name="strain" valueReference="0" description="Gauge strain, sampled at each sample instant" causality="input" variability="continuous">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="actuator_voltage" valueReference="1" description="Voltage for the piezo driver, held between samples; the current strain sample feeds through at once" causality="output" variability="discrete" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="law" valueReference="2" description="Control law: 1 = P, E = (Kp/d1)(strain - strain_reference); 2 = strain rate, E = (Kd/d1) F(s)(strain - strain_reference), F(s) = s wc^2/(s^2 + 2 zc wc s + wc^2); 3 = PPF, xi'' + 2 zf wf xi' + wf^2 xi = wf^2 (strain - strain_reference), E = -(Gp/d1) xi" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3" min="1" max="3"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="proportional_gain" valueReference="3" description="Kp of the P law, in moment per unit strain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="600"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="rate_gain" valueReference="4" description="Kd of the strain-rate law, in moment per unit strain rate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="20"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="differentiator_frequency" valueReference="5" description="Corner wc/2pi of the strain-rate law's band-limited differentiator, below the Nyquist frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="20" min="0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="differentiator_damping" valueReference="6" description="Damping ratio zc of the band-limited differentiator" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.7" min="0" max="1000"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="ppf_gain" valueReference="7" description="Gp of the PPF law, in moment per unit strain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="2000"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="ppf_frequency" valueReference="8" description="PPF filter frequency wf/2pi, set to the plant's first natural frequency (9.615 Hz for Table I), below the Nyquist frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="9.615" min="0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="ppf_damping" valueReference="9" description="PPF filter damping ratio zf" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.5" min="0" max="1000"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="piezo_constant" valueReference="10" description="Actuator constant d1 (moment per volt) the gains are divided by; nonzero" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/V" start="0.001"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="voltage_min" valueReference="11" description="Lower limit of actuator_voltage" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" start="-150"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="voltage_max" valueReference="12" description="Upper limit of actuator_voltage, not below voltage_min" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" start="150"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="strain_reference" valueReference="13" description="Desired strain the laws act on the error from" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="sample_period" valueReference="14" description="The controller's sample period; every communication step must be a whole multiple of it (in Model Exchange each sample is a time event)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001" min="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies="1" dependenciesKind="dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2" dependencies="1 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
