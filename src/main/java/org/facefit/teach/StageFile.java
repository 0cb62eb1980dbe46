package org.facefit.teach;

import java.nio.file.Path;

/**
 * The files written for one stage of the teaching stepper: its picture {@code teach-N-name.png} and
 * its numbers {@code teach-N-name.csv} ({@link StageTable}, {@code rows} data rows under the header).
 */
public record StageFile(Stage stage, Path png, Path csv, int rows) {}
