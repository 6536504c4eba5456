<ServerManagerConfiguration>
  <!-- How the filters' outputs are shown: the spectrum's line chart (output port 1 of
       LaplaceBeltramiEigenvectors). Kept apart from LaplaceBeltrami.xml, whose filter proxies are
       expanded from their base proxies (FlattenProxies.py); these derive from ParaView's own. -->
  <ProxyGroup name="representations">
    <!-- ================================================================== -->
    <!-- The line chart of the spectrum (output port 1 of LaplaceBeltramiEigenvectors, chosen by its
         Representation hint): ParaView's XYChartRepresentation with other defaults. ParaView 5.11
         plots every column against the row index by default (only a fixed list of column names,
         such as Time or arc_length, becomes the X axis); these overrides plot Eigenvalue against
         the Index column instead, with markers, and hide the Index series. -->
    <ChartRepresentationProxy name="LaplaceBeltramiSpectrumRepresentation"
                              class="vtkXYChartRepresentation"
                              base_proxygroup="representations"
                              base_proxyname="XYChartRepresentation"
                              processes="client|dataserver|renderserver"
                              post_creation="SetChartTypeToLine">
      <Documentation>
        Line chart of the Laplace-Beltrami spectrum: Eigenvalue against Index, with markers.
        Otherwise the same as ParaView's line chart representation.
      </Documentation>
      <IntVectorProperty name="UseIndexForXAxis" command="SetUseIndexForXAxis"
                         number_of_elements="1" default_values="0" override="1">
        <BooleanDomain name="bool"/>
        <Documentation>When set, the row index is used for the X axis; otherwise the column XArrayName. Default off.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="XArrayName" command="SetXAxisSeriesName"
                            number_of_elements="1" default_values="Index" override="1">
        <ChartSeriesListDomain name="array_list" hide_partial_arrays="1">
          <RequiredProperties>
            <Property function="Input" name="Input"/>
            <Property function="FieldDataSelection" name="AttributeType"/>
          </RequiredProperties>
        </ChartSeriesListDomain>
        <Documentation>The column on the X axis when UseIndexForXAxis is off. Default Index.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="EnableWidgetDecorator">
            <Property name="UseIndexForXAxis" function="boolean_invert"/>
          </PropertyWidgetDecorator>
        </Hints>
      </StringVectorProperty>
      <!-- No ChartSeriesSelectionDomain here: its defaults would show every column. -->
      <StringVectorProperty name="SeriesVisibility" command="SetSeriesVisibility"
                            clean_command="ClearSeriesVisibilities"
                            element_types="2 0" number_of_elements="4"
                            number_of_elements_per_command="2" repeat_command="1"
                            default_values="Eigenvalue;1;Index;0" default_values_delimiter=";"
                            override="1">
        <Documentation>Which columns are plotted, as (name, visibility) pairs. Default: Eigenvalue shown, Index hidden.</Documentation>
        <Hints>
          <SeriesEditor supports_reordering="1"/>
        </Hints>
      </StringVectorProperty>
      <StringVectorProperty name="SeriesMarkerStyle" command="SetMarkerStyle"
                            clean_command="ClearMarkerStyles"
                            element_types="2 0" number_of_elements_per_command="2"
                            repeat_command="1" override="1">
        <ChartSeriesSelectionDomain name="array_list" hide_partial_arrays="0"
                                    default_mode="value" default_value="4">
          <RequiredProperties>
            <Property function="Input" name="Input"/>
            <Property function="FieldDataSelection" name="AttributeType"/>
            <Property function="CompositeIndexSelection" name="CompositeDataSetIndex"/>
          </RequiredProperties>
        </ChartSeriesSelectionDomain>
        <Documentation>The marker of each series (0 none, 1 cross, 2 plus, 3 square, 4 circle, 5 diamond). Default circle, so that repeated eigenvalues show as separate points.</Documentation>
      </StringVectorProperty>
    </ChartRepresentationProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
