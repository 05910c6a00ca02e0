package io.github.stpiwc.trajectory;

import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * What the CSV parser's complaint means, in plain words and with its line: never the parser's class
 * names ({@code org.apache.commons.csv.CSVException}) nor its wrapping of one exception in another.
 *
 * @param line    the 1-based line the parser names, 0 when it names none
 * @param problem what is wrong, one line
 */
record CsvProblem(long line, String problem) {

    /** "at line: 1,234" or "(startline 1,234)" or "(line 1,234)", the number grouped in the default locale. */
    private static final Pattern LINE = Pattern.compile("(?:at line:?|startline|\\(line)\\s*([0-9][0-9,.\\u00a0\\u202f' ]*)");
    /** A class name the parser puts before its message ({@code org.apache.commons.csv.CSVException: }). */
    private static final Pattern CLASS_NAME = Pattern.compile("(?:[a-z][a-z0-9_]*\\.)+[A-Z]\\w*(?:Exception|Error): ");

    /** The problem of a parser's failure, from the innermost cause, which says it without wrapping. */
    static CsvProblem of(Throwable failure) {
        Throwable root = failure;
        while (root.getCause() != null && root.getCause() != root) {
            root = root.getCause();
        }
        String message = String.valueOf(root.getMessage());
        long line = 0;
        Matcher m = LINE.matcher(message);
        if (m.find()) {
            String digits = m.group(1).replaceAll("[^0-9]", "");
            if (!digits.isEmpty() && digits.length() < 12) {
                line = Long.parseLong(digits);
            }
        }
        String lower = message.toLowerCase(Locale.ROOT);
        String problem;
        if (lower.contains("invalid character between encapsulated token and delimiter")) {
            problem = "a quoted field goes on after its closing quote (a quote inside a quoted field is written twice, "
                    + "\"\")";
        } else if (lower.contains("eof reached before encapsulated token finished")) {
            problem = "a quoted field is never closed: the file ends before its closing quote (\")";
        } else if (lower.contains("eof while processing escape sequence")) {
            problem = "the file ends inside an escape sequence";
        } else {
            problem = CLASS_NAME.matcher(message).replaceAll("").trim();
        }
        return new CsvProblem(line, problem);
    }
}
