// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LaplaceBeltramiColorMaps.h
 * @brief Colour maps of the eigenvector arrays in ParaView: diverging and centred on 0.
 *
 * ParaView 5.11 has no proxy XML hint for the colour map of an array: it gives every array name
 * a lookup table (proxy group "lookup_tables", registered as "<array>.PVLookupTable") with the
 * user's default preset and the data range [min, max]. An eigenvector is defined up to sign and
 * its sign pattern is what matters, so `Eigenvector_NNN` arrays read best on a diverging map
 * whose middle colour is 0.
 *
 * LaplaceBeltramiColorMapsInitialize(), run by ParaView when the plugin loads (paraview_add_plugin
 * INITIALIZERS), observes the proxy manager. When a lookup table for an `Eigenvector_NNN` array
 * is created, it applies the preset "Cool to Warm" and sets the symmetric range [-m, m], m the
 * largest |value| of that array over the outputs of the LaplaceBeltramiEigenvectors filters of
 * the session. ParaView's default rescale mode ("Grow and update on Apply") then keeps it
 * centred while the data stays within [-m, m], also when the array is picked in the toolbar;
 * "Rescale to data range" gives [min, max] as usual, and so does paraview.simple.ColorBy(), which
 * rescales to the data range after creating the map (call RescaleTransferFunction(-m, m) after it).
 * 5.11 has no symmetric rescale mode, so later explicit rescales are not re-centred.
 *
 * Nothing is changed when the user saved defaults for that array name (settings
 * `array_lookup_tables.<name>` or `standard_presets.<name>`), nor while a state file loads. The
 * eigenvector output's active scalars are `Eigenvector_001` (set by the filter), so the GUI colours
 * by it on Apply. This runs in the GUI, pvpython and pvbatch alike, wherever the plugin is loaded
 * on the client.
 */
#ifndef LaplaceBeltramiColorMaps_h
#define LaplaceBeltramiColorMaps_h

/// Registers the observer; does nothing on processes without a proxy manager (servers).
void LaplaceBeltramiColorMapsInitialize();

#endif
